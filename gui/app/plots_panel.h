#pragma once
// The live plots: the six TickCharts of a run in a grid, with pause, rolling window (seconds of
// run time), zoom reset and PNG export of each chart.
#include <QTimer>
#include <QWidget>
#include <vector>

#include "plot/tick_chart.h"

class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QPushButton;
class QToolButton;

namespace visgrasp::app {

class PlotsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlotsPanel(QWidget* parent = nullptr);

  // Buffers a record; the charts get the buffered ones together every kFeedMs (one replot per
  // batch instead of one per 40 ms), so plotting costs the GUI thread little at any tick rate.
  void append(const TickRecord& r);
  static constexpr int kFeedMs = 100;
  // Hands the buffered records to the charts now (tests, exports).
  void flush();
  void clear();
  // Replaces every chart's data by a whole run (a replay's seek).
  void setRecords(const std::vector<TickRecord>& ticks);
  void setPaused(bool paused);
  bool paused() const;
  void setTimeWindow(double seconds);
  double timeWindow() const;
  void setImageSize(QSize size);
  void setTarget(std::optional<QPointF> target_xz);
  // Compares finished runs: the time charts draw them (plot::TickChart::setOverlay) and a bar
  // says which, with "Back to live"; empty: the live run again.
  void compare(const std::vector<plot::OverlayRun>& runs);
  bool comparing() const { return !compared_.isEmpty(); }
  QPushButton* liveButton() const { return live_; }

  plot::TickChart* chart(plot::ChartKind kind) const;
  const std::vector<plot::TickChart*>& charts() const { return charts_; }
  // Writes every chart as NAME.png into dir (created when missing); false with a message.
  bool exportAll(const QString& dir, QString* error);
  // Asks for a folder (a new one may be typed), exports, then reports through exported().
  void askExportAll();

 signals:
  // What an export did: "6 plots written into DIR", or the error.
  void exported(const QString& text, bool error);
  // "Back to live" was clicked.
  void liveRequested();

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void exportOne(plot::TickChart* chart);
  void layoutBar();

  std::vector<plot::TickChart*> charts_;
  std::vector<TickRecord> pending_;
  QTimer feed_;
  QToolButton* pause_ = nullptr;
  QDoubleSpinBox* window_ = nullptr;
  QWidget *head_ = nullptr, *tail_ = nullptr;
  QGridLayout* bar_ = nullptr;
  bool one_row_ = true;
  QWidget* compare_bar_ = nullptr;
  QLabel* compare_text_ = nullptr;
  QPushButton* live_ = nullptr;
  QString compared_;  // "1, 3": the runs compared (empty: live)
};

}  // namespace visgrasp::app
