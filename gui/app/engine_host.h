#pragma once
// The window's handle on the engine: owns the Engine and the QThread it ticks in (the engine is
// created there), and posts every engine-thread call as a queued invocation. Lives in the GUI
// thread. It holds the run's state as the engine reports it (open, running, recording): the
// window's buttons and status bar show these, never a copy of their own.
#include <QObject>
#include <QPointer>
#include <QThread>
#include <functional>
#include <vector>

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
  // Opens source and robot (closing what was open), records into `record_dir` when not empty
  // (from the first tick), then starts ticking when `start`.
  void open(const QString& source, const QString& robot, Pace pace, bool start,
            const QString& record_dir = {});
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
  // The run (EngineSnapshot::run) of the last open() or seek posted: older snapshots are stale.
  long currentRun() const { return opens_; }
  bool running() const { return running_; }
  bool recording() const { return recording_; }
  const QString& recordingDir() const { return recording_dir_; }
  const QString& source() const { return source_; }
  const QString& robot() const { return robot_; }

 signals:
  // Emitted in the GUI thread once open() finished (ok false: see failed()).
  void opened(bool ok, const QString& source, const QString& robot);
  void runningChanged(bool running);
  void recordingChanged(bool recording, const QString& dir);
  // A seek finished: the records of the re-run, frames 0..frame.
  void seekDone(long frame, bool ok, const std::vector<visgrasp::TickRecord>& ticks);

 private:
  void post(std::function<void()> fn);
  // Posts `fn`, then reports the engine's running state back to the GUI thread.
  void postReporting(std::function<void(Engine*)> fn);
  void setRunning(bool running);

  QThread thread_;
  Engine* engine_ = nullptr;  // engine thread; deleted there
  QString source_, robot_;    // GUI thread: what was opened last
  Pace pace_ = Pace::RealTime;
  bool open_ = false;
  long opens_ = 0;
  bool running_ = false;
  bool recording_ = false;
  QString recording_dir_;
};

}  // namespace visgrasp::app
