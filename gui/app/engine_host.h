#pragma once
// The window's handle on the engine: owns the Engine and the QThread it ticks in (the engine is
// created there), and posts every engine-thread call as a queued invocation. Lives in the GUI
// thread.
#include <QObject>
#include <QPointer>
#include <QThread>
#include <functional>

#include "runtime/engine.h"

namespace visgrasp::app {

class EngineHost : public QObject {
  Q_OBJECT

 public:
  explicit EngineHost(QObject* parent = nullptr);
  ~EngineHost() override;  // closes the engine and joins its thread

  // The engine (lives in the engine thread). Its thread-safe methods (setParams, setDesired,
  // emergencyStop, latest, params) may be called directly from the GUI thread.
  Engine* engine() const { return engine_; }

  // ---- Queued to the engine thread; results come back as signals. ----
  // Opens source and robot (closing what was open), then starts ticking when `start`.
  void open(const QString& source, const QString& robot, Pace pace, bool start);
  void start();
  void pause();
  void stopRun();
  void close();
  void startRecording(const QString& dir);
  void stopRecording();
  // One tick (stepping a paused replay); the snapshot arrives through snapshotReady.
  void tickOnce();
  // Replay: re-opens the current source and ticks through frames 0..frame, so that the engine
  // shows `frame` with the state (and the current gains) a replay would have reached there.
  void seekReplay(long frame);

  // Blocks until the engine thread has handled everything posted before (tests).
  void sync();

  bool isOpen() const { return open_; }
  const QString& source() const { return source_; }
  const QString& robot() const { return robot_; }

 signals:
  // Emitted in the GUI thread once open() finished (ok false: see failed()).
  void opened(bool ok, const QString& source, const QString& robot);
  void recordingChanged(bool recording, const QString& dir);
  void seekDone(long frame, bool ok);

 private:
  void post(std::function<void()> fn);

  QThread thread_;
  Engine* engine_ = nullptr;  // engine thread; deleted there
  QString source_, robot_;    // GUI thread: what was opened last
  Pace pace_ = Pace::RealTime;
  bool open_ = false;
};

}  // namespace visgrasp::app
