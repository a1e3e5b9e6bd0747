#include "app/status_panel.h"

#include <QCoreApplication>
#include <QLabel>
#include <QStatusBar>
#include <algorithm>
#include <cmath>
#include <vector>

namespace visgrasp::app {

LatencyStats latencyStats(const std::deque<double>& samples) {
  LatencyStats out;
  out.count = int(samples.size());
  if (samples.empty()) return out;
  std::vector<double> v(samples.begin(), samples.end());
  auto rank = [&](double q) {  // nearest rank: the ceil(q n)-th smallest
    const std::size_t k = std::size_t(std::max(1.0, std::ceil(q * double(v.size())))) - 1;
    std::nth_element(v.begin(), v.begin() + long(k), v.end());
    return v[k];
  };
  out.median = rank(0.5);
  out.p95 = rank(0.95);
  return out;
}

StatusPanel::StatusPanel(QStatusBar* bar) : QObject(bar), bar_(bar) {
  behavior_ = make(tr("Active behaviour and control status"));
  outcome_ = make(tr("How the run ended"));
  outcome_->setVisible(false);
  fps_ = make(tr("Camera frame rate (frames dropped so far)"));
  tick_ = make(tr("Engine tick rate"));
  latency_label_ = make(tr("Frame capture to command sent: median and 95th percentile over the "
                           "last %1 ticks")
                            .arg(kLatencyWindow));
  cond_ = make(tr("Condition number of the matrix the control law inverts"));
  link_ = make(tr("Robot link state"));
  rec_ = make(tr("Recording"));
  estop_ = make(tr("Emergency stop"));
  bar_->addWidget(behavior_, 1);
  bar_->addWidget(outcome_);
  for (QLabel* l : {fps_, tick_, latency_label_, cond_, link_, rec_, estop_})
    bar_->addPermanentWidget(l);
  setRecording(Recording::Off, {});
  setLink(tr("no robot"), "#808080");
  rate_timer_.setInterval(500);
  connect(&rate_timer_, &QTimer::timeout, this, &StatusPanel::showRates);
  rate_timer_.start();
}

QLabel* StatusPanel::make(const QString& tip) {
  auto* l = new QLabel(bar_);
  l->setToolTip(tip);
  l->setContentsMargins(6, 0, 6, 0);
  l->setTextFormat(Qt::RichText);
  return l;
}

void StatusPanel::addSample(const EngineSnapshot& s) {
  if (!wall_.isValid()) wall_.start();
  const double now = wall_.nsecsElapsed() * 1e-9;
  if (!seen_.empty() && s.tick < seen_.back().tick) seen_.clear();  // a new run
  seen_.push_back({now, s.tick, s.frames_dropped});
  frames_dropped_ = s.frames_dropped;
  while (seen_.size() > 2 && now - seen_.front().wall > 2.0) seen_.pop_front();
  if (!std::isfinite(s.latency_ms)) return;
  latency_.push_back(s.latency_ms);
  while (int(latency_.size()) > kLatencyWindow) latency_.pop_front();
}

void StatusPanel::show(const EngineSnapshot& s) {
  const TickRecord& r = s.record;
  nothing_.clear();
  behavior_text_ =
      tr("%1 · %2 · t = %3 s · frame %4")
          .arg(QCoreApplication::translate("visgrasp::events", behaviorName(r.behavior)),
               QCoreApplication::translate("visgrasp::status", statusName(r.status)))
          .arg(r.time, 0, 'f', 2)
          .arg(r.frame);
  setRunState(run_state_);
  showRates();
  const LatencyStats l = latencyStats(latency_);
  latency_label_->setText(tr("latency %1 / %2 ms").arg(l.median, 0, 'f', 1).arg(l.p95, 0, 'f', 1));
  cond_->setText(std::isfinite(r.cond) ? tr("cond %1").arg(r.cond, 0, 'g', 3) : tr("cond –"));
  if (const auto& l = s.link_stats; l.frames_sent > 0)
    link_->setToolTip(tr("Robot line: %1 frames sent, %2 received, %3 bad, %4 dropped, "
                         "%5 reconnects")
                          .arg(l.frames_sent)
                          .arg(l.frames_received)
                          .arg(l.resyncs)
                          .arg(l.dropped)
                          .arg(l.reconnects));
  estop_->setText(s.estop
                      ? tr("<b style=\"color:#ffffff;background:#d0342c\">&nbsp;E-STOP&nbsp;</b>")
                      : QString());
}

void StatusPanel::setLink(const QString& text, const QString& colour) {
  link_->setText(tr("robot: <b style=\"color:%1\">%2</b>").arg(colour, text.toHtmlEscaped()));
}

void StatusPanel::setOutcome(const QString& text, bool failed) {
  outcome_->setText(QStringLiteral("<b style=\"color:#ffffff;background:%1\">&nbsp;%2&nbsp;</b>")
                        .arg(failed ? "#d0342c" : "#2e9d41", text.toHtmlEscaped()));
  outcome_->setVisible(!text.isEmpty());
}

namespace {
constexpr double kRateWindow = 2.0;  // s of wall time
}

// Both rates over the last two seconds up to now: with no new tick (paused, ended) they fall to
// zero instead of staying at their last value.
double StatusPanel::tickRate() const {
  const double now = wall_.isValid() ? wall_.nsecsElapsed() * 1e-9 : 0.0;
  auto first = std::find_if(seen_.begin(), seen_.end(),
                            [&](const Seen& x) { return x.wall >= now - kRateWindow; });
  if (first == seen_.end() || seen_.back().tick == first->tick || now <= first->wall) return 0.0;
  return double(seen_.back().tick - first->tick) / (now - first->wall);
}

double StatusPanel::frameRate() const {
  const double now = wall_.isValid() ? wall_.nsecsElapsed() * 1e-9 : 0.0;
  auto first = std::find_if(seen_.begin(), seen_.end(),
                            [&](const Seen& x) { return x.wall >= now - kRateWindow; });
  if (first == seen_.end() || seen_.back().tick == first->tick || now <= first->wall) return 0.0;
  const double frames = double(seen_.back().tick - first->tick) +
                        double(seen_.back().dropped - first->dropped);
  return frames / (now - first->wall);
}

void StatusPanel::showRates() {
  if (seen_.empty()) {
    fps_->clear();
    tick_->clear();
    return;
  }
  fps_->setText(tr("camera %1 fps").arg(frameRate(), 0, 'f', 1) +
                (frames_dropped_ > 0 ? tr(" (%1 dropped)").arg(frames_dropped_) : QString()));
  tick_->setText(tr("engine %1 Hz").arg(tickRate(), 0, 'f', 1));
}

QString StatusPanel::rateText() const {
  return tick_->text();
}

void StatusPanel::setRunState(const QString& state) {
  run_state_ = state;
  if (behavior_text_.isEmpty() && state.isEmpty()) {
    behavior_->setText(nothing_.isEmpty() ? QString()
                                          : QStringLiteral("<b style=\"color:#a02020\">%1</b>")
                                                .arg(nothing_.toHtmlEscaped()));
    return;
  }
  QString text = behavior_text_.toHtmlEscaped();
  if (!state.isEmpty())
    text = QStringLiteral("<b style=\"color:#b06000\">%1</b>%2")
               .arg(state.toHtmlEscaped(), text.isEmpty() ? QString() : " · " + text);
  behavior_->setText(text);
}

QString StatusPanel::behaviorText() const {
  return behavior_->text();
}

void StatusPanel::clearRun(const QString& what) {
  seen_.clear();
  latency_.clear();
  frames_dropped_ = 0;
  behavior_text_.clear();
  nothing_ = what;
  setRunState({});
  showRates();
  latency_label_->clear();
  cond_->clear();
  estop_->clear();
}

QString StatusPanel::linkText() const {
  return link_->text();
}

void StatusPanel::setRecording(Recording state, const QString& dir) {
  switch (state) {
    case Recording::On:
      rec_->setText(tr("<b style=\"color:#d0342c\">● REC</b>"));
      rec_->setToolTip(tr("Recording into %1").arg(dir));
      break;
    case Recording::Armed:
      rec_->setText(tr("<b style=\"color:#b06000\">◎ REC armed</b>"));
      rec_->setToolTip(tr("The next run records into %1 from its first tick").arg(dir));
      break;
    case Recording::Off:
      rec_->setText(tr("<span style=\"color:#909090\">○ rec</span>"));
      rec_->setToolTip(tr("Recording"));
      break;
  }
}

QString StatusPanel::recordingText() const {
  return rec_->text();
}

}  // namespace visgrasp::app
