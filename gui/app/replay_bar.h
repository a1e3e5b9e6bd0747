#pragma once
// Replay of a recorded run through the engine: a time slider (seek), play/pause, speed 0.25x to
// 8x and frame steps. The bar is the replay's clock: it asks the engine for one tick per frame
// period / speed, and for the next only once the previous snapshot arrived (never queues ticks).
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace visgrasp::app {

class EngineHost;

class ReplayBar : public QWidget {
  Q_OBJECT

 public:
  explicit ReplayBar(EngineHost* host, QWidget* parent = nullptr);

  // A run was opened (frame count and rate from its folder); the bar starts paused at frame 0.
  bool load(const QString& run_dir, QString* error);
  void unload();
  bool loaded() const { return frames_ > 0; }

  long frames() const { return frames_; }
  long currentFrame() const { return current_; }
  double speed() const;
  void setSpeed(double speed);
  bool playing() const { return timer_.isActive() || waiting_; }
  bool seeking() const { return seeking_; }

  // The engine showed `frame` (from each snapshot's record.frame).
  void frameShown(long frame, double time);

  QSlider* slider() const { return slider_; }

 public slots:
  void play();
  void pause();
  void togglePlay();
  void stepForward();
  void stepBack();
  void seek(long frame);

 private:
  void onTimer();
  void updateLabel();

  EngineHost* host_;
  QTimer timer_;
  QSlider* slider_ = nullptr;
  QToolButton* play_ = nullptr;
  QComboBox* speed_ = nullptr;
  QLabel* label_ = nullptr;
  long frames_ = 0, current_ = -1;
  double rate_ = 30.0, time_ = 0.0, duration_ = 0.0;
  QElapsedTimer wait_clock_;
  bool waiting_ = false;  // a tick was asked for, its snapshot not yet seen
  bool seeking_ = false;
  bool resume_after_seek_ = false;
};

}  // namespace visgrasp::app
