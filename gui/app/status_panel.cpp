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
  setRecording(false, {});
  setLink(tr("no robot"), "#808080");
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
  while (seen_.size() > 2 && now - seen_.front().wall > 2.0) seen_.pop_front();
  if (!std::isfinite(s.latency_ms)) return;
  latency_.push_back(s.latency_ms);
  while (int(latency_.size()) > kLatencyWindow) latency_.pop_front();
}

void StatusPanel::show(const EngineSnapshot& s) {
  const TickRecord& r = s.record;
  behavior_->setText(
      tr("%1 · %2 · t = %3 s · frame %4")
          .arg(QCoreApplication::translate("visgrasp::events", behaviorName(r.behavior)),
               QCoreApplication::translate("visgrasp::status", statusName(r.status)))
          .arg(r.time, 0, 'f', 2)
          .arg(r.frame));
  fps_->setText(tr("camera %1 fps").arg(frameRate(), 0, 'f', 1) +
                (s.frames_dropped > 0 ? tr(" (%1 dropped)").arg(s.frames_dropped) : QString()));
  tick_->setText(tr("engine %1 Hz").arg(tickRate(), 0, 'f', 1));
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
  if (s.recording != recording_) setRecording(s.recording, {});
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

double StatusPanel::tickRate() const {
  if (seen_.size() < 2 || seen_.back().wall <= seen_.front().wall) return 0.0;
  return double(seen_.back().tick - seen_.front().tick) / (seen_.back().wall - seen_.front().wall);
}

double StatusPanel::frameRate() const {
  if (seen_.size() < 2 || seen_.back().wall <= seen_.front().wall) return 0.0;
  const double frames = double(seen_.back().tick - seen_.front().tick) +
                        double(seen_.back().dropped - seen_.front().dropped);
  return frames / (seen_.back().wall - seen_.front().wall);
}

QString StatusPanel::linkText() const {
  return link_->text();
}

void StatusPanel::setRecording(bool on, const QString& dir) {
  recording_ = on;
  rec_->setText(on ? tr("<b style=\"color:#d0342c\">● REC</b>")
                   : tr("<span style=\"color:#909090\">○ rec</span>"));
  rec_->setToolTip(on && !dir.isEmpty() ? tr("Recording into %1").arg(dir) : tr("Recording"));
}

}  // namespace visgrasp::app
