#include "plot/tick_chart.h"

#include <QCoreApplication>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QMouseEvent>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace visgrasp::plot {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr int kReplotMs = 40;  // PlotJuggler's replot period
// Points a channel keeps at most: beyond, every second one goes (the whole run stays, at half
// the resolution), so memory is bounded however long the run (12000: 6.7 min at 30 Hz in full).
constexpr size_t kMaxPoints = 12000;

QString behaviorLabel(Behavior b) {
  switch (b) {
    case Behavior::Idle:
      return QCoreApplication::translate("visgrasp::plot", "idle");
    case Behavior::Search:
      return QCoreApplication::translate("visgrasp::plot", "search");
    case Behavior::ApproachFar:
      return QCoreApplication::translate("visgrasp::plot", "approach far");
    case Behavior::ApproachNear:
      return QCoreApplication::translate("visgrasp::plot", "approach near");
    case Behavior::Grasp:
      return QCoreApplication::translate("visgrasp::plot", "grasp");
    case Behavior::Avoid:
      return QCoreApplication::translate("visgrasp::plot", "avoid");
    case Behavior::Safety:
      return QCoreApplication::translate("visgrasp::plot", "safety");
    case Behavior::Done:
      return QCoreApplication::translate("visgrasp::plot", "done");
  }
  return QStringLiteral("?");
}

QColor behaviorColor(Behavior b) {
  switch (b) {
    case Behavior::ApproachFar:
      return QColor(31, 119, 180);
    case Behavior::ApproachNear:
      return QColor(214, 39, 40);
    case Behavior::Grasp:
      return QColor(44, 160, 44);
    case Behavior::Avoid:
      return QColor(255, 127, 14);
    case Behavior::Safety:
      return QColor(140, 86, 75);
    case Behavior::Search:
      return QColor(148, 103, 189);
    case Behavior::Idle:
    case Behavior::Done:
      return QColor(127, 127, 127);
  }
  return Qt::gray;
}

// Colours of the thesis's Fig. 4.13 (a): far tl blue, far br red, near tl green, near br purple.
const QColor kBlue(31, 119, 180), kRed(214, 39, 40), kGreen(44, 160, 44), kPurple(148, 103, 189),
    kGrey(90, 90, 90);

bool finitePoint(const QPointF& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

QPointF nanPoint() {
  const double n = std::numeric_limits<double>::quiet_NaN();
  return {n, n};
}

// A tick interval of 1, 2 or 5 times a power of ten giving about `ticks` intervals over span.
double niceStep(double span, int ticks) {
  const double raw = span / std::max(1, ticks);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

void setLinearRange(QValueAxis* axis, double lo, double hi, int ticks) {
  const double step = niceStep(hi - lo, ticks);
  const int decimals = std::clamp(int(-std::floor(std::log10(step) + 1e-9)), 0, 6);
  axis->setTickType(QValueAxis::TicksDynamic);
  // Anchored a hair above 0: ticks are accumulated in floating point, and a zero tick at -1e-17
  // would be labelled "-0.0".
  axis->setTickAnchor(step * 1e-7);
  axis->setTickInterval(step);
  axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
  axis->setRange(lo, hi);
}

}  // namespace

int featureSetUsed(const TickRecord& r) {
  if (r.behavior == Behavior::ApproachFar) return 0;
  if (r.behavior == Behavior::ApproachNear) return 1;
  if (!r.features.allFinite()) return -1;
  if (r.far.allFinite() && (r.features - r.far).cwiseAbs().maxCoeff() < 1e-9) return 0;
  if (r.near.allFinite() && (r.features - r.near).cwiseAbs().maxCoeff() < 1e-9) return 1;
  return -1;
}

const char* chartKindName(ChartKind kind) {
  switch (kind) {
    case ChartKind::Features:
      return "features";
    case ChartKind::Velocities:
      return "velocities";
    case ChartKind::Path:
      return "path";
    case ChartKind::Joints:
      return "joints";
    case ChartKind::Depth:
      return "depth";
    case ChartKind::Error:
      return "error";
  }
  return "?";
}

// Consecutive points of one channel drawn by one series.
struct TickChart::Segment {
  QXYSeries* series = nullptr;
  std::deque<std::pair<double, QPointF>> points;  // (run time, point)
  int key = 0;
};

// One legend entry: how to get its points from a record and how to draw them.
struct TickChart::Channel {
  enum class Mode {
    Trace,   // a line through the values over time (windowed)
    First,   // markers at the first finite value of each slot (the start)
    Latest,  // markers at the latest finite values (the current goal)
    Fixed,   // markers set from outside (the target)
  };
  QString name;
  QColor color;
  Mode mode = Mode::Trace;
  Qt::PenStyle style = Qt::SolidLine;
  bool right_axis = false;
  bool scatter = false;
  QScatterSeries::MarkerShape shape = QScatterSeries::MarkerShapeCircle;
  double marker_size = 10.0;
  bool hollow = false;
  // Values of a record; NaN points are "none". Trace channels use the first entry only.
  std::function<QList<QPointF>(const TickRecord&)> values;
  // Trace channels split into one series per key (the path coloured by behaviour).
  std::function<int(const TickRecord&)> key;
  std::deque<Segment> segments;
  bool dirty = true;
  bool overlay = false;  // a compared run's curve (setOverlay), not the live run's
};

TickChart::TickChart(ChartKind kind, QGraphicsItem* parent) : QChart(parent), kind_(kind) {
  timer_.setSingleShot(true);
  timer_.setInterval(kReplotMs);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (onScreen()) replot();  // else it stays dirty: drawn when shown (TickChartView)
  });
  connect(this, &QChart::plotAreaChanged, this, [this] {
    if (kind_ == ChartKind::Path && follow_) fitEqualAspect();
  });
  setBackgroundBrush(Qt::white);
  setBackgroundRoundness(0);
  setMargins(QMargins(6, 6, 6, 6));
  QFont title_font = titleFont();
  title_font.setPointSizeF(12.0);
  title_font.setBold(true);
  setTitleFont(title_font);
  setTitle(defaultTitle(kind));
  legend()->setAlignment(Qt::AlignBottom);
  legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);  // lines show their dash style
  legend()->setShowToolTips(true);  // the whole name of an entry the chart's width cut short
  QFont legend_font = legend()->font();
  legend_font.setPointSizeF(9.0);
  legend()->setFont(legend_font);
  build();
  fitAxes();
}

TickChart::~TickChart() = default;

QString TickChart::defaultTitle(ChartKind kind) {
  switch (kind) {
    case ChartKind::Features:
      return tr("Features in the image");
    case ChartKind::Velocities:
      return tr("Velocity commands");
    case ChartKind::Path:
      return tr("Robot path (top view)");
    case ChartKind::Joints:
      return tr("Arm joints and tilt");
    case ChartKind::Depth:
      return tr("Target depth");
    case ChartKind::Error:
      return tr("Feature error");
  }
  return {};
}

QValueAxis* TickChart::valueAxis(Qt::Alignment side, const QString& title) {
  auto* axis = new QValueAxis(this);
  axis->setTitleText(title);
  QFont f = axis->titleFont();
  f.setPointSizeF(10.0);
  f.setBold(false);
  axis->setTitleFont(f);
  QFont lf = axis->labelsFont();
  lf.setPointSizeF(9.0);
  axis->setLabelsFont(lf);
  axis->setGridLineColor(QColor(225, 225, 225));
  addAxis(axis, side);
  return axis;
}

TickChart::Channel& TickChart::addChannel(
    const QString& name, const QColor& color,
    std::function<std::optional<QPointF>(const TickRecord&)> value) {
  auto c = std::make_unique<Channel>();
  c->name = name;
  c->color = color;
  if (value) {
    c->values = [value = std::move(value)](const TickRecord& r) {
      const std::optional<QPointF> p = value(r);
      return QList<QPointF>{p && finitePoint(*p) ? *p : nanPoint()};
    };
  }
  channels_.push_back(std::move(c));
  return *channels_.back();
}

void TickChart::build() {
  using Mode = Channel::Mode;
  auto timeValue = [](auto f) {
    return [f](const TickRecord& r) -> std::optional<QPointF> { return QPointF(r.time, f(r)); };
  };
  switch (kind_) {
    case ChartKind::Features: {
      auto* u = valueAxis(Qt::AlignTop, tr("u (px)"));
      auto* v = valueAxis(Qt::AlignLeft, tr("v (px)"));
      v->setReverse(true);  // image rows grow downwards
      x_axis_ = u;
      y_axis_ = v;
      auto corner = [](bool near, int i) {
        return [near, i](const TickRecord& r) -> std::optional<QPointF> {
          const bool found = near ? r.near_found : r.far_found;
          const Eigen::Vector4d& f = near ? r.near : r.far;
          if (!found) return std::nullopt;
          return QPointF(f[2 * i], f[2 * i + 1]);
        };
      };
      addChannel(tr("far TL"), kBlue, corner(false, 0));
      addChannel(tr("far BR"), kRed, corner(false, 1));
      addChannel(tr("near TL"), kGreen, corner(true, 0));
      addChannel(tr("near BR"), kPurple, corner(true, 1));
      auto desired = [](int set) {
        return [set](const TickRecord& r) {
          if (featureSetUsed(r) != set || !r.desired.allFinite()) return QList<QPointF>{};
          return QList<QPointF>{{r.desired[0], r.desired[1]}, {r.desired[2], r.desired[3]}};
        };
      };
      for (int set = 0; set < 2; ++set) {
        Channel& c =
            addChannel(set == 0 ? tr("goal far") : tr("goal near"), Qt::black, nullptr);
        c.mode = Mode::Latest;
        c.scatter = true;
        c.shape = set == 0 ? QScatterSeries::MarkerShapeRectangle
                           : QScatterSeries::MarkerShapeRotatedRectangle;
        c.marker_size = 13.0;
        c.hollow = true;
        c.values = desired(set);
      }
      Channel& start = addChannel(tr("start"), Qt::black, nullptr);
      start.mode = Mode::First;
      start.scatter = true;
      start.marker_size = 9.0;
      start.values = [](const TickRecord& r) {
        QList<QPointF> p(4, nanPoint());
        if (r.far_found) p[0] = {r.far[0], r.far[1]}, p[1] = {r.far[2], r.far[3]};
        if (r.near_found) p[2] = {r.near[0], r.near[1]}, p[3] = {r.near[2], r.near[3]};
        return p;
      };
      break;
    }
    case ChartKind::Velocities: {
      x_axis_ = valueAxis(Qt::AlignBottom, tr("time (s)"));
      y_axis_ = valueAxis(Qt::AlignLeft, tr("v_B (m/s)"));
      y_axis_right_ = valueAxis(Qt::AlignRight, tr("ω, dθ (rad/s)"));
      addChannel(tr("v_B"), Qt::black, timeValue([](auto& r) { return r.u[0]; }));
      const QString names[] = {tr("ω_B"), tr("dθ1"), tr("dθ2")};
      const QColor colors[] = {kBlue, kRed, kGreen};
      for (int i = 1; i < 4; ++i) {
        Channel& c =
            addChannel(names[i - 1], colors[i - 1], timeValue([i](auto& r) { return r.u[i]; }));
        c.right_axis = true;
      }
      break;
    }
    case ChartKind::Path: {
      x_axis_ = valueAxis(Qt::AlignBottom, tr("x, lateral (m)"));
      y_axis_ = valueAxis(Qt::AlignLeft, tr("z (m)"));
      Channel& path = addChannel(tr("path"), kBlue, [](const TickRecord& r) {
        return std::optional<QPointF>(QPointF(r.base.x, r.base.z));
      });
      path.key = [](const TickRecord& r) { return int(r.behavior); };
      Channel& start = addChannel(tr("start"), Qt::black, [](const TickRecord& r) {
        return std::optional<QPointF>(QPointF(r.base.x, r.base.z));
      });
      start.mode = Mode::First;
      start.scatter = true;
      start.marker_size = 9.0;
      Channel& target = addChannel(tr("target"), kRed, nullptr);
      target.mode = Mode::Fixed;
      target.scatter = true;
      target.shape = QScatterSeries::MarkerShapeStar;
      target.marker_size = 16.0;
      break;
    }
    case ChartKind::Joints: {
      x_axis_ = valueAxis(Qt::AlignBottom, tr("time (s)"));
      y_axis_ = valueAxis(Qt::AlignLeft, tr("angle (°)"));
      addChannel(tr("θ1"), kBlue,
                 timeValue([](auto& r) { return r.arm.theta1 * kRadToDeg; }));
      addChannel(tr("θ2"), kRed, timeValue([](auto& r) { return r.arm.theta2 * kRadToDeg; }));
      addChannel(tr("tilt"), kGreen,
                 timeValue([](auto& r) { return r.arm.tilt() * kRadToDeg; }));
      addChannel(tr("tilt goal"), kGreen,
                 timeValue([](auto& r) { return r.tilt_desired * kRadToDeg; }))
          .style = Qt::DashLine;
      addChannel(tr("heading"), kGrey,
                 timeValue([](auto& r) { return r.base.heading * kRadToDeg; }))
          .style = Qt::DotLine;
      break;
    }
    case ChartKind::Depth: {
      x_axis_ = valueAxis(Qt::AlignBottom, tr("time (s)"));
      y_axis_ = valueAxis(Qt::AlignLeft, tr("depth (m)"));
      addChannel(tr("z1 est."), kBlue,
                 timeValue([](auto& r) { return r.depth_est[0]; }));
      addChannel(tr("z2 est."), kRed,
                 timeValue([](auto& r) { return r.depth_est[1]; }));
      addChannel(tr("z1 true"), kBlue, timeValue([](auto& r) { return r.depth_true[0]; })).style =
          Qt::DashLine;
      addChannel(tr("z2 true"), kRed, timeValue([](auto& r) { return r.depth_true[1]; })).style =
          Qt::DashLine;
      break;
    }
    case ChartKind::Error: {
      x_axis_ = valueAxis(Qt::AlignBottom, tr("time (s)"));
      addChannel(tr("‖f_d − f‖₁"), kBlue, timeValue([](auto& r) { return r.error_norm1; }));
      setLogScale(log_);
      break;
    }
  }
  for (auto& c : channels_) {
    if (!c->key) c->segments.push_back({});
  }
  for (auto& c : channels_) {
    for (auto& s : c->segments) {
      QXYSeries* series = nullptr;
      if (c->scatter) {
        auto* sc = new QScatterSeries(this);
        sc->setMarkerShape(c->shape);
        sc->setMarkerSize(c->marker_size);
        sc->setColor(c->color);
        sc->setBorderColor(c->color);
        if (c->hollow) {
          sc->setBrush(Qt::NoBrush);
          sc->setPen(QPen(c->color, 2.0));
        }
        series = sc;
      } else {
        auto* line = new QLineSeries(this);
        line->setPen(QPen(c->color, 2.0, c->style));
        series = line;
      }
      series->setName(c->name);
      addSeries(series);
      series->attachAxis(x_axis_);
      series->attachAxis(c->right_axis ? y_axis_right_ : y_axis_);
      s.series = series;
    }
  }
}

void TickChart::append(const TickRecord& r) {
  ingest(r);
  bound();
  scheduleReplot();
}

void TickChart::setRecords(const std::vector<TickRecord>& run) {
  clear();
  for (const TickRecord& r : run) ingest(r);
  bound();
  dirty_ = true;
  replot();
}

void TickChart::clear() {
  for (auto& c : channels_) {
    if (c->overlay) continue;
    if (c->key) {
      for (auto& s : c->segments) {
        removeSeries(s.series);
        delete s.series;
      }
      c->segments.clear();
    } else {
      c->segments.front().points.clear();
    }
    c->dirty = true;
  }
  t_first_.reset();
  t_last_.reset();
  setTarget(target_);
  scheduleReplot();
}

void TickChart::ingest(const TickRecord& r) {
  if (!std::isfinite(r.time)) return;
  if (t_last_ && r.time < *t_last_ - 1e-9) clear();  // time went back: a new run
  if (!t_first_) t_first_ = r.time;
  t_last_ = r.time;
  for (auto& c : channels_) {
    if (c->mode == Channel::Mode::Fixed || !c->values) continue;
    const QList<QPointF> v = c->values(r);
    if (c->mode == Channel::Mode::Trace) {
      if (v.isEmpty() || !finitePoint(v.front())) continue;
      if (c->key) {
        const int k = c->key(r);
        if (c->segments.empty() || c->segments.back().key != k) {
          Segment s;
          s.key = k;
          if (!c->segments.empty() && !c->segments.back().points.empty())
            s.points.push_back(c->segments.back().points.back());  // joins the segments
          auto* line = new QLineSeries(this);
          const QColor color = behaviorColor(Behavior(k));
          line->setPen(QPen(color, 2.0, c->style));
          line->setName(behaviorLabel(Behavior(k)));
          addSeries(line);
          line->attachAxis(x_axis_);
          line->attachAxis(y_axis_);
          s.series = line;
          c->segments.push_back(std::move(s));
        }
      }
      c->segments.back().points.emplace_back(r.time, v.front());
      c->dirty = true;
      continue;
    }
    auto& pts = c->segments.front().points;
    if (c->mode == Channel::Mode::Latest) {
      QList<QPointF> finite;
      for (const QPointF& p : v)
        if (finitePoint(p)) finite.push_back(p);
      if (finite.isEmpty()) continue;
      pts.clear();
      for (const QPointF& p : finite) pts.emplace_back(r.time, p);
      c->dirty = true;
    } else {  // First: one slot per value, filled once
      if (pts.size() < size_t(v.size())) pts.resize(v.size(), {r.time, nanPoint()});
      for (int i = 0; i < v.size(); ++i) {
        if (!finitePoint(pts[i].second) && finitePoint(v[i])) {
          pts[i] = {r.time, v[i]};
          c->dirty = true;
        }
      }
    }
  }
}

void TickChart::bound() {
  for (auto& c : channels_) {
    if (c->mode != Channel::Mode::Trace || c->overlay) continue;
    size_t n = 0;
    for (const auto& seg : c->segments) n += seg.points.size();
    if (n <= kMaxPoints) continue;
    for (auto& seg : c->segments) {
      std::deque<std::pair<double, QPointF>> kept;
      for (size_t i = 0; i < seg.points.size(); ++i)
        if (i % 2 == 0 || i + 1 == seg.points.size()) kept.push_back(seg.points[i]);
      seg.points.swap(kept);
    }
    c->dirty = true;
  }
}

std::pair<double, double> TickChart::shownTimes() const {
  const double inf = std::numeric_limits<double>::infinity();
  if (!(window_ > 0.0) || !t_last_ || overlaid_) return {-inf, inf};
  return {*t_last_ - window_ - 1e-9, inf};
}

bool TickChart::onScreen() const {
  // A chart in no view (a figure being saved) is drawn; in views, only when one is visible.
  if (!scene() || scene()->views().isEmpty()) return true;
  for (const QGraphicsView* v : scene()->views())
    if (v->isVisible() && !v->visibleRegion().isEmpty()) return true;
  return false;
}

void TickChart::scheduleReplot() {
  dirty_ = true;
  if (!paused_ && !timer_.isActive()) timer_.start();
}

void TickChart::replot() {
  if (paused_) return;
  timer_.stop();
  const auto [lo, hi] = shownTimes();
  const bool time_x = kind_ != ChartKind::Features && kind_ != ChartKind::Path;
  // About two points per pixel column of the plot area: more cannot be seen.
  const int columns = std::max(100, int(plotArea().width()));
  for (auto& c : channels_) {
    if (c->overlay != overlaid_) continue;  // hidden: drawn when shown again (still dirty)
    if (!c->dirty && !window_moved_) continue;
    c->dirty = false;
    const bool log_y = kind_ == ChartKind::Error && log_;
    for (auto& s : c->segments) {
      QList<QPointF> pts;
      pts.reserve(qsizetype(std::min<size_t>(s.points.size(), 4 * size_t(columns))));
      const auto first = std::lower_bound(
          s.points.begin(), s.points.end(), lo,
          [](const std::pair<double, QPointF>& a, double t) { return a.first < t; });
      const size_t n = size_t(s.points.end() - first);
      if (time_x && c->mode == Channel::Mode::Trace && n > 4 * size_t(columns)) {
        // Min and max of each column, in time order: the curve's envelope is kept exactly.
        const double t0 = first->first, t1 = s.points.back().first;
        const double width = std::max(1e-12, (t1 - t0) / columns);
        for (auto it = first; it != s.points.end();) {
          const int col = int((it->first - t0) / width);
          auto lo_it = s.points.end(), hi_it = s.points.end();
          for (; it != s.points.end() && int((it->first - t0) / width) == col; ++it) {
            const QPointF& p = it->second;
            if (!finitePoint(p) || (log_y && p.y() <= 0.0)) continue;
            if (lo_it == s.points.end() || p.y() < lo_it->second.y()) lo_it = it;
            if (hi_it == s.points.end() || p.y() > hi_it->second.y()) hi_it = it;
          }
          if (lo_it == s.points.end()) continue;
          if (lo_it->first > hi_it->first) std::swap(lo_it, hi_it);
          pts.push_back(lo_it->second);
          if (hi_it != lo_it) pts.push_back(hi_it->second);
        }
      } else {
        const size_t stride = std::max<size_t>(1, n / (4 * size_t(columns)));
        size_t i = 0;
        for (auto it = first; it != s.points.end(); ++it, ++i) {
          const QPointF& p = it->second;
          if ((i % stride != 0 && i + 1 != n) || !finitePoint(p) || (log_y && p.y() <= 0.0))
            continue;
          pts.push_back(p);
        }
      }
      s.series->replace(pts);
    }
    if (c->key) {  // one legend entry per behaviour: the first segment of each key shows it
      std::vector<int> seen;
      for (auto& s : c->segments) {
        const bool first = std::find(seen.begin(), seen.end(), s.key) == seen.end();
        seen.push_back(s.key);
        for (QLegendMarker* m : legend()->markers(s.series)) m->setVisible(first);
      }
    }
  }
  dirty_ = false;
  window_moved_ = false;
  if (follow_) fitAxes();
  emit replotted();
}

void TickChart::setTimeWindow(double seconds) {
  window_ = std::isfinite(seconds) && seconds > 0.0 ? seconds : 0.0;
  window_moved_ = true;
  scheduleReplot();
}

void TickChart::setPaused(bool paused) {
  paused_ = paused;
  if (paused_) {
    timer_.stop();
  } else if (dirty_) {
    replot();
  }
}

void TickChart::setFollow(bool follow) {
  follow_ = follow;
  if (follow_) {
    zoomReset();
    fitAxes();
  }
}

void TickChart::setImageSize(QSize size) {
  if (size.width() > 0 && size.height() > 0) image_size_ = size;
  if (follow_) fitAxes();
}

void TickChart::setTarget(std::optional<QPointF> target_xz) {
  target_ = target_xz && finitePoint(*target_xz) ? target_xz : std::nullopt;
  for (auto& c : channels_) {
    if (c->mode != Channel::Mode::Fixed) continue;
    c->segments.front().points.clear();
    if (target_) c->segments.front().points.emplace_back(0.0, *target_);
    c->dirty = true;
  }
  scheduleReplot();
}

void TickChart::setLogScale(bool log) {
  if (kind_ != ChartKind::Error) return;
  log_ = log;
  QAbstractAxis* old = y_axis_;
  if (log_) {
    auto* axis = new QLogValueAxis(this);
    axis->setBase(10.0);
    axis->setLabelFormat(QStringLiteral("%g"));
    axis->setMinorTickCount(8);
    axis->setMinorGridLineColor(QColor(240, 240, 240));
    axis->setGridLineColor(QColor(210, 210, 210));
    axis->setTitleText(tr("error (px)"));
    QFont f = axis->titleFont();
    f.setPointSizeF(10.0);
    f.setBold(false);
    axis->setTitleFont(f);
    addAxis(axis, Qt::AlignLeft);
    y_axis_ = axis;
  } else {
    y_axis_ = valueAxis(Qt::AlignLeft, tr("error (px)"));
  }
  for (auto& c : channels_) {
    for (auto& s : c->segments) {
      if (old) s.series->detachAxis(old);
      s.series->attachAxis(y_axis_);
    }
    c->dirty = true;
  }
  if (old) {
    removeAxis(old);
    delete old;
  }
  scheduleReplot();
}

void TickChart::setOverlay(const std::vector<OverlayRun>& runs) {
  if (!timeAxis()) return;
  // The compared runs' curves of before go.
  for (auto it = channels_.begin(); it != channels_.end();) {
    if (!(*it)->overlay) {
      ++it;
      continue;
    }
    removeSeries((*it)->segments.front().series);
    delete (*it)->segments.front().series;
    it = channels_.erase(it);
  }
  overlaid_ = !runs.empty();
  overlay_end_ = 0.0;
  std::vector<Channel*> live;
  for (auto& c : channels_) {
    for (auto& s : c->segments) s.series->setVisible(!overlaid_);
    c->dirty = true;
    if (c->mode == Channel::Mode::Trace && !c->key && c->values) live.push_back(c.get());
  }
  // Colour says the run, the line style says the curve.
  constexpr Qt::PenStyle kStyles[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine, Qt::DashDotLine,
                                      Qt::DashDotDotLine};
  for (const OverlayRun& run : runs) {
    if (run.ticks.empty()) continue;
    const double t0 = run.ticks.front().time;
    overlay_end_ = std::max(overlay_end_, run.ticks.back().time - t0);
    for (size_t i = 0; i < live.size(); ++i) {
      auto c = std::make_unique<Channel>();
      c->name = QStringLiteral("%1 %2").arg(run.label, live[i]->name);
      c->color = run.color;
      c->style = kStyles[i % std::size(kStyles)];
      c->right_axis = live[i]->right_axis;
      c->overlay = true;
      Segment s;
      for (const TickRecord& r : run.ticks) {
        const QList<QPointF> v = live[i]->values(r);
        if (v.isEmpty() || !finitePoint(v.front())) continue;
        s.points.emplace_back(r.time - t0, QPointF(r.time - t0, v.front().y()));
      }
      auto* line = new QLineSeries(this);
      line->setPen(QPen(c->color, 2.0, c->style));
      line->setName(c->name);
      addSeries(line);
      line->attachAxis(x_axis_);
      line->attachAxis(c->right_axis ? y_axis_right_ : y_axis_);
      s.series = line;
      c->segments.push_back(std::move(s));
      channels_.push_back(std::move(c));
    }
  }
  static_cast<QValueAxis*>(x_axis_)->setTitleText(overlaid_ ? tr("time from the run's start (s)")
                                                            : tr("time (s)"));
  window_moved_ = true;
  dirty_ = true;
  replot();
}

int TickChart::pointCount(const QString& channel) const {
  const auto [lo, hi] = shownTimes();
  for (const auto& c : channels_) {
    if (c->name != channel) continue;
    int n = 0;
    for (const auto& s : c->segments)
      for (const auto& [t, p] : s.points) n += finitePoint(p) && t >= lo ? 1 : 0;
    return n;
  }
  return -1;
}

QXYSeries* TickChart::seriesOf(const QString& channel) const {
  for (const auto& c : channels_)
    if (c->name == channel) return c->segments.empty() ? nullptr : c->segments.front().series;
  return nullptr;
}

void TickChart::fitAxes() {
  if (kind_ == ChartKind::Features) {
    // Fewer labels in a small chart: they never run together (nor turn into "...").
    const QRectF area = plotArea();
    const int u_ticks = area.width() > 10 ? std::clamp(int(area.width() / 45), 2, 8) : 8;
    const int v_ticks = area.height() > 10 ? std::clamp(int(area.height() / 30), 2, 6) : 6;
    setLinearRange(static_cast<QValueAxis*>(x_axis_), 0.0, image_size_.width(), u_ticks);
    setLinearRange(static_cast<QValueAxis*>(y_axis_), 0.0, image_size_.height(), v_ticks);
    return;
  }
  if (kind_ == ChartKind::Path) {
    fitEqualAspect();
    return;
  }
  // Time on x: the window [lo, lo + window] scrolling with the data, or the whole run.
  double t0 = t_first_.value_or(0.0), t1 = t_last_.value_or(0.0);
  if (overlaid_) {
    t0 = 0.0, t1 = std::max(overlay_end_, 1.0);
  } else if (window_ > 0.0) {
    t0 = std::max(t0, t1 - window_);
    t1 = t0 + window_;
  } else if (t1 - t0 < 1e-6) {
    t1 = t0 + 1.0;
  }
  // Labels about 70 px apart (they never run together in a narrow chart), rows 35 px.
  const QRectF area = plotArea();
  const int x_ticks = area.width() > 10 ? std::clamp(int(area.width() / 70), 2, 8) : 6;
  const int y_ticks = area.height() > 10 ? std::clamp(int(area.height() / 35), 2, 6) : 5;
  setLinearRange(static_cast<QValueAxis*>(x_axis_), t0, t1, x_ticks);

  struct Range {
    QValueAxis* axis;
    double lo, hi;
  };
  std::vector<Range> linear;
  for (const bool right : {false, true}) {
    QAbstractAxis* axis = right ? y_axis_right_ : y_axis_;
    if (!axis) continue;
    const bool log_y = axis->type() == QAbstractAxis::AxisTypeLogValue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const double shown_from = shownTimes().first;
    for (const auto& c : channels_) {
      if (c->right_axis != right || c->overlay != overlaid_) continue;
      for (const auto& s : c->segments)
        for (const auto& [t, p] : s.points) {
          if (t < shown_from || !finitePoint(p) || (log_y && p.y() <= 0.0)) continue;
          lo = std::min(lo, p.y());
          hi = std::max(hi, p.y());
        }
    }
    if (log_y) {
      auto* log_axis = static_cast<QLogValueAxis*>(axis);
      if (!(lo <= hi)) lo = 1.0, hi = 100.0;
      double e0 = std::floor(std::log10(lo)), e1 = std::ceil(std::log10(hi));
      if (e1 <= e0) e1 = e0 + 1;
      log_axis->setRange(std::pow(10.0, e0), std::pow(10.0, e1));
      continue;
    }
    if (!(lo <= hi)) lo = -1.0, hi = 1.0;
    if (hi - lo < 1e-9) {
      // A constant: a range with short, round labels around it.
      const double pad = std::max(0.05, 0.05 * std::abs(hi));
      lo -= pad, hi += pad;
    } else {
      const double pad = 0.06 * (hi - lo);
      lo -= pad, hi += pad;
    }
    linear.push_back({static_cast<QValueAxis*>(axis), lo, hi});
  }
  if (linear.size() == 2) {
    // Two value axes (velocities): put their zeros at the same height, so that one zero line and
    // one grid serve both. Each range becomes [-f S, (1 - f) S] with the same share f below zero.
    double f = 0.0;
    for (Range& r : linear) {
      r.lo = std::min(r.lo, 0.0), r.hi = std::max(r.hi, 0.0);
      f = std::max(f, -r.lo / (r.hi - r.lo));
    }
    f = std::clamp(f, 0.0, 1.0);
    for (Range& r : linear) {
      double s = 0.0;
      if (f > 0.0) s = std::max(s, -r.lo / f);
      if (f < 1.0) s = std::max(s, r.hi / (1.0 - f));
      r.lo = -f * s, r.hi = (1.0 - f) * s;
    }
    linear[1].axis->setGridLineVisible(false);
  }
  for (const Range& r : linear) setLinearRange(r.axis, r.lo, r.hi, y_ticks);
}

void TickChart::fitEqualAspect() {
  if (fitting_) return;
  fitting_ = true;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, z0 = x0, z1 = -x0;
  for (const auto& c : channels_)
    for (const auto& s : c->segments)
      for (const auto& [t, p] : s.points) {
        if (!finitePoint(p)) continue;
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
        z0 = std::min(z0, p.y()), z1 = std::max(z1, p.y());
      }
  if (!(x0 <= x1)) x0 = -0.5, x1 = 0.5, z0 = -0.2, z1 = 1.0;
  const double span = std::max({x1 - x0, z1 - z0, 0.2});
  const double pad = 0.08 * span;
  double w = x1 - x0 + 2 * pad, h = z1 - z0 + 2 * pad;
  const QRectF area = plotArea();
  if (area.width() > 10 && area.height() > 10) {
    // Metres per pixel equal on both axes: widen the shorter range.
    const double scale = std::max(w / area.width(), h / area.height());
    w = scale * area.width();
    h = scale * area.height();
  }
  const double cx = 0.5 * (x0 + x1), cz = 0.5 * (z0 + z1);
  setLinearRange(static_cast<QValueAxis*>(x_axis_), cx - w / 2, cx + w / 2,
                 std::max(2, int(area.width() / 90)));
  setLinearRange(static_cast<QValueAxis*>(y_axis_), cz - h / 2, cz + h / 2,
                 std::max(2, int(area.height() / 70)));
  fitting_ = false;
}

TickChartView::TickChartView(TickChart* chart, QWidget* parent)
    : QChartView(chart, parent), chart_(chart) {
  setRenderHint(QPainter::Antialiasing);
  setRubberBand(QChartView::RectangleRubberBand);
  setToolTip(tr("Drag to zoom; right click or double click to follow the data again"));
}

void TickChartView::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::RightButton) {
    e->accept();
    return;
  }
  QChartView::mousePressEvent(e);
}

void TickChartView::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() == Qt::RightButton) {  // instead of QChartView's zoom out
    chart_->setFollow(true);
    e->accept();
    return;
  }
  QChartView::mouseReleaseEvent(e);
  if (chart_->isZoomed()) chart_->setFollow(false);
}

void TickChartView::paintEvent(QPaintEvent* e) {
  if (chart_->isDirty() && !chart_->isPaused()) chart_->replot();
  QChartView::paintEvent(e);
}

void TickChartView::mouseDoubleClickEvent(QMouseEvent* e) {
  chart_->setFollow(true);
  e->accept();
}

}  // namespace visgrasp::plot
