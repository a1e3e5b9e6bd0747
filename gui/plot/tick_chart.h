#pragma once
// Charts of a run fed with TickRecord rows (thesis Fig. 4.4 (a)-(d), 4.13 (b)): one class, one
// kind per figure, used both for the window's live plots and for visgrasp-cli's PNG figures.
//
// Live use: append() buffers each record and arms a single-shot 40 ms replot timer (PlotJuggler
// style), so a 30 Hz stream costs at most 25 redraws a second and never one per point. Batch use
// (figures, replay): setRecords() loads a whole run and replots at once.
#include <QChart>
#include <QChartView>
#include <QPointF>
#include <QSize>
#include <QTimer>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "behavior/tick_record.h"

class QAbstractAxis;
class QValueAxis;
class QXYSeries;

namespace visgrasp::plot {

enum class ChartKind {
  Features,    // (a) feature trajectories in the image plane, u right, v down, px
  Velocities,  // (b) v_B (m/s, left axis); w_B, dtheta1, dtheta2 (rad/s, right axis) vs time
  Path,        // (c) base path from above: x lateral vs z forward, equal aspect, m
  Joints,      // (d) theta1, theta2, camera tilt (and its goal), base heading vs time, degrees
  Depth,       // 4.13 (b) estimated and true depth of both corners vs time, m
  Error,       // ||f_d - f||_1 vs time, px, log or linear axis
};

// File stem used by writeRunFigures(): "features", "velocities", "path", "joints", ...
const char* chartKindName(ChartKind kind);
// Which feature set the law used in a tick: 0 far, 1 near, -1 unknown (from the behaviour, else
// by comparing the features with the far and near ones).
int featureSetUsed(const TickRecord& r);

inline constexpr ChartKind kAllChartKinds[] = {ChartKind::Features, ChartKind::Velocities,
                                               ChartKind::Path,     ChartKind::Joints,
                                               ChartKind::Depth,    ChartKind::Error};

// A finished run drawn over the others in the time charts (the run list's comparison): its ticks
// (time from the run's start), its name in the legend and its colour.
struct OverlayRun {
  QString label;  // "run 2"
  QColor color;
  std::vector<TickRecord> ticks;
};

// One chart of a run. Lives in the GUI thread (the thread that appends).
class TickChart : public QChart {
  Q_OBJECT

 public:
  explicit TickChart(ChartKind kind, QGraphicsItem* parent = nullptr);
  ~TickChart() override;

  ChartKind kind() const { return kind_; }
  // The translated default title of a kind ("Features in the image", ...).
  static QString defaultTitle(ChartKind kind);

  // Adds one record; the display follows within 40 ms (unless paused).
  void append(const TickRecord& r);
  // Replaces the contents by a whole run and redraws at once.
  void setRecords(const std::vector<TickRecord>& run);
  void clear();
  // Redraws now what append() has buffered (the timer calls this while the chart is on screen).
  void replot();

  // Rolling window in seconds of run time shown; 0 (the default) shows the whole run. The chart
  // keeps the whole run whatever the window (bounded: older points are thinned out).
  void setTimeWindow(double seconds);
  double timeWindow() const { return window_; }
  // While paused the data keep being buffered but the display stays as it is.
  void setPaused(bool paused);
  bool isPaused() const { return paused_; }
  bool isDirty() const { return dirty_; }
  // Axis ranges follow the data unless the user zoomed in; setFollow(true) resets the zoom.
  void setFollow(bool follow);
  bool isFollowing() const { return follow_; }

  // Image size of the feature chart's axes (0..width, 0..height), px.
  void setImageSize(QSize size);
  // Target position on the floor plane (x lateral, z forward, m) for the path chart.
  void setTarget(std::optional<QPointF> target_xz);
  // Error chart: logarithmic (default) or linear y axis.
  void setLogScale(bool log);
  bool logScale() const { return log_; }

  // The time charts (all but Features and Path) draw these runs instead of the live one, each
  // run in its colour, each curve of the chart in a line style of its own, time from each
  // run's start; empty: the live run again (its data kept coming meanwhile). Legend and series
  // names: "LABEL CHANNEL" ("run 2 θ1").
  void setOverlay(const std::vector<OverlayRun>& runs);
  bool overlaid() const { return overlaid_; }
  // Whether the chart has a time axis (the kinds setOverlay applies to).
  bool timeAxis() const { return kind_ != ChartKind::Features && kind_ != ChartKind::Path; }

  // Number of points of a channel within the window (for tests and status lines);
  // channel names are the legend names.
  int pointCount(const QString& channel) const;
  // The drawn series of a channel (the first segment for segmented channels), or nullptr.
  QXYSeries* seriesOf(const QString& channel) const;

 signals:
  void replotted();

 private:
  struct Channel;
  struct Segment;

  void build();
  Channel& addChannel(const QString& name, const QColor& color,
                      std::function<std::optional<QPointF>(const TickRecord&)> value);
  void ingest(const TickRecord& r);
  void bound();  // keeps each channel within kMaxPoints (halving old resolution)
  std::pair<double, double> shownTimes() const;  // the window's run times
  bool onScreen() const;
  void fitAxes();
  void fitEqualAspect();
  void scheduleReplot();
  QValueAxis* valueAxis(Qt::Alignment side, const QString& title);

  ChartKind kind_;
  std::vector<std::unique_ptr<Channel>> channels_;
  QTimer timer_;
  double window_ = 0.0;
  bool paused_ = false;
  bool follow_ = true;
  bool log_ = true;
  bool dirty_ = false;
  bool window_moved_ = false;
  bool fitting_ = false;
  bool overlaid_ = false;
  double overlay_end_ = 0.0;  // s: the longest overlaid run
  std::optional<double> t_first_, t_last_;
  std::optional<QPointF> target_;
  QSize image_size_{640, 480};
  QAbstractAxis* x_axis_ = nullptr;
  QAbstractAxis* y_axis_ = nullptr;        // left (or only) value axis
  QAbstractAxis* y_axis_right_ = nullptr;  // velocities: rad/s
  std::optional<Behavior> last_behavior_;
};

// A QChartView for a TickChart: rubber-band zoom (stops the axes following the data), right
// click or double click to return to following, antialiased.
class TickChartView : public QChartView {
  Q_OBJECT

 public:
  explicit TickChartView(TickChart* chart, QWidget* parent = nullptr);
  TickChart* tickChart() const { return chart_; }

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void paintEvent(QPaintEvent* e) override;  // a chart not drawn while hidden is drawn first

 private:
  TickChart* chart_;
};

}  // namespace visgrasp::plot
