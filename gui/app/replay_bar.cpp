#include "app/replay_bar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QProxyStyle>
#include <QStyle>
#include <QToolButton>

#include "app/engine_host.h"
#include "runtime/frame_source.h"

namespace visgrasp::app {

namespace {
constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};

// A click on the slider's groove jumps there (the platform default steps a page towards it).
class JumpClickStyle : public QProxyStyle {
 public:
  int styleHint(StyleHint hint, const QStyleOption* option, const QWidget* widget,
                QStyleHintReturn* ret) const override {
    if (hint == QStyle::SH_Slider_AbsoluteSetButtons) return Qt::LeftButton;
    return QProxyStyle::styleHint(hint, option, widget, ret);
  }
};
}  // namespace

ReplayBar::ReplayBar(EngineHost* host, QWidget* parent) : QWidget(parent), host_(host) {
  auto* h = new QHBoxLayout(this);
  h->setContentsMargins(4, 2, 4, 2);
  auto button = [&](QStyle::StandardPixmap icon, const QString& tip) {
    auto* b = new QToolButton(this);
    b->setIcon(style()->standardIcon(icon));
    b->setToolTip(tip);
    b->setAutoRaise(true);
    h->addWidget(b);
    return b;
  };
  auto* back = button(QStyle::SP_MediaSkipBackward, tr("Previous frame (Left)"));
  play_ = button(QStyle::SP_MediaPlay, tr("Play / pause the replay"));
  auto* fwd = button(QStyle::SP_MediaSkipForward, tr("Next frame (Right)"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setToolTip(tr("Seek: the engine replays the run up to the chosen frame"));
  slider_->setTracking(false);  // seek on release, not on every pixel of a drag
  auto* jump = new JumpClickStyle;
  jump->setParent(slider_);
  slider_->setStyle(jump);
  h->addWidget(slider_, 1);
  label_ = new QLabel(this);
  label_->setMinimumWidth(190);
  h->addWidget(label_);
  speed_ = new QComboBox(this);
  for (double s : kSpeeds) speed_->addItem(QStringLiteral("%1×").arg(s), s);
  speed_->setCurrentIndex(2);
  speed_->setToolTip(tr("Replay speed"));
  h->addWidget(speed_);

  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &ReplayBar::onTimer);
  connect(back, &QToolButton::clicked, this, &ReplayBar::stepBack);
  connect(fwd, &QToolButton::clicked, this, &ReplayBar::stepForward);
  connect(play_, &QToolButton::clicked, this, &ReplayBar::togglePlay);
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (v != current_) seek(v);
  });
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] {
    if (timer_.isActive()) timer_.start(int(1000.0 / (rate_ * speed())));
  });
  connect(host_, &EngineHost::seekDone, this, [this](long frame, bool ok, const std::vector<TickRecord>&) {
    seeking_ = false;
    if (ok) current_ = frame;
    updateLabel();
    if (resume_after_seek_) play();
  });
  updateLabel();
}

bool ReplayBar::load(const QString& run_dir, QString* error) {
  runtime::RunSource run(run_dir);
  if (!run.open(error)) {
    unload();
    return false;
  }
  frames_ = run.frameCount();
  rate_ = run.frameRate() > 0 ? run.frameRate() : 30.0;
  duration_ = run.recordedTicks().empty() ? frames_ / rate_ : run.recordedTicks().back().time;
  current_ = -1;
  time_ = 0;
  QSignalBlocker b(slider_);
  slider_->setRange(0, int(std::max<long>(0, frames_ - 1)));
  slider_->setValue(0);
  slider_->setPageStep(int(std::max(1.0, rate_)));
  updateLabel();
  return true;
}

void ReplayBar::unload() {
  timer_.stop();
  waiting_ = false;
  frames_ = 0;
  current_ = -1;
  updateLabel();
}

double ReplayBar::speed() const {
  return speed_->currentData().toDouble();
}

void ReplayBar::setSpeed(double s) {
  int best = 0;
  for (int i = 0; i < speed_->count(); ++i)
    if (std::abs(speed_->itemData(i).toDouble() - s) <
        std::abs(speed_->itemData(best).toDouble() - s))
      best = i;
  speed_->setCurrentIndex(best);
}

void ReplayBar::play() {
  if (!loaded()) return;
  resume_after_seek_ = false;
  if (current_ >= frames_ - 1) seek(0), resume_after_seek_ = true;
  if (seeking_) return;
  timer_.start(int(1000.0 / (rate_ * speed())));
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
}

void ReplayBar::pause() {
  timer_.stop();
  resume_after_seek_ = false;
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
}

void ReplayBar::togglePlay() {
  if (timer_.isActive())
    pause();
  else
    play();
}

void ReplayBar::onTimer() {
  // The engine has not shown the last frame yet: skip a beat (give up waiting after a second,
  // e.g. when the source ended without a snapshot).
  if (seeking_ || (waiting_ && wait_clock_.elapsed() < 1000)) return;
  if (current_ >= frames_ - 1) {
    pause();
    return;
  }
  waiting_ = true;
  wait_clock_.start();
  host_->tickOnce();
}

void ReplayBar::stepForward() {
  pause();
  if (!loaded() || seeking_ || current_ >= frames_ - 1) return;
  waiting_ = true;
  wait_clock_.start();
  host_->tickOnce();
}

void ReplayBar::stepBack() {
  pause();
  if (current_ > 0) seek(current_ - 1);
}

void ReplayBar::seek(long frame) {
  if (!loaded()) return;
  frame = std::clamp<long>(frame, 0, frames_ - 1);
  resume_after_seek_ = timer_.isActive();
  timer_.stop();
  seeking_ = true;
  waiting_ = false;
  host_->seekReplay(frame);
  QSignalBlocker b(slider_);
  slider_->setValue(int(frame));
  label_->setText(tr("seeking frame %1…").arg(frame));
}

void ReplayBar::frameShown(long frame, double time) {
  if (!loaded()) return;
  waiting_ = false;
  if (seeking_) return;  // intermediate ticks of a seek
  current_ = frame;
  time_ = time;
  QSignalBlocker b(slider_);
  slider_->setValue(int(frame));
  updateLabel();
}

void ReplayBar::updateLabel() {
  if (!loaded()) {
    label_->setText(tr("no run loaded"));
    return;
  }
  label_->setText(tr("frame %1 / %2   %3 s / %4 s")
                      .arg(std::max<long>(current_, 0))
                      .arg(frames_ - 1)
                      .arg(time_, 0, 'f', 2)
                      .arg(duration_, 0, 'f', 2));
}

}  // namespace visgrasp::app
