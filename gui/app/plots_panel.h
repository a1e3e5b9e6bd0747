#pragma once
// The live plots: the six TickCharts of a run in a grid, with pause, rolling window (seconds of
// run time), zoom reset and PNG export of each chart.
#include <QWidget>
#include <vector>

#include "plot/tick_chart.h"

class QDoubleSpinBox;
class QToolButton;

namespace visgrasp::app {

class PlotsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlotsPanel(QWidget* parent = nullptr);

  void append(const TickRecord& r);
  void clear();
  void setPaused(bool paused);
  bool paused() const;
  void setTimeWindow(double seconds);
  double timeWindow() const;
  void setImageSize(QSize size);
  void setTarget(std::optional<QPointF> target_xz);

  plot::TickChart* chart(plot::ChartKind kind) const;
  const std::vector<plot::TickChart*>& charts() const { return charts_; }
  // Writes every chart as NAME.png into dir; false with a message.
  bool exportAll(const QString& dir, QString* error) const;

 private:
  void exportOne(plot::TickChart* chart);

  std::vector<plot::TickChart*> charts_;
  QToolButton* pause_ = nullptr;
  QDoubleSpinBox* window_ = nullptr;
};

}  // namespace visgrasp::app
