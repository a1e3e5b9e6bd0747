#pragma once
// The engine: one tick per frame (features, control, arbitration, command) on its own thread:
// the closed loop of behavior/closed_loop.h, the same as `simulate` runs, over the source and
// the robot opened by URI.
// It never touches a widget; observers get an immutable snapshot per tick, and everything they
// change (parameters, desired features, start/stop, e-stop) is applied at the next tick boundary.
#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "behavior/arbiter.h"
#include "behavior/tick_record.h"
#include "config/params.h"
#include "robot/serial_link.h"
#include "sim/target_truth.h"
#include "vision/detector.h"

namespace visgrasp {

class Robot;
class ClosedLoop;
class FrameProvider;
class Perceiver;
struct SimSource;
namespace runtime {
class FrameSource;
class FrameGrabber;
class Recorder;
class RunSource;
}  // namespace runtime

// An arbiter event's text in the language of the installed translation (context
// "visgrasp::events"); with none, its English text.
QString eventText(const BehaviorEvent& e);

// Everything one tick did, immutable once published.
struct EngineSnapshot {
  long run = 0;   // which open() of the engine this tick belongs to (1 for the first)
  long tick = 0;
  cv::Mat frame;                // CV_8UC1, this tick's frame (shared, never written again)
  vision::Detection detection;  // with candidates, for display
  // The camera this tick's features are in: features, desired features and depths are pinhole
  // (undistorted) pixels; `lens` maps them to the frame's own pixels (vision::distortPoint).
  CameraModel camera;
  vision::Lens lens;
  TickRecord record;            // features, desired, depth, command, joints, behaviour...
  DesiredFeatures desired;
  std::optional<TargetTruth> truth;                   // simulation only
  std::vector<BehaviorEvent> events;                  // events of this tick
  double detect_ms = 0, control_ms = 0, tick_ms = 0;  // timings of this tick
  double latency_ms = 0;                              // frame capture to command sent
  long frames_dropped = 0;               // total so far (live sources: newest frame wins)
  double frame_rate = 0, tick_rate = 0;  // measured, 1/s
  bool recording = false;
  bool running = false;
  bool estop = false;
  QString held;  // why the robot is held at rest until the operator presses Start (empty: not)
  QString source, robot, link_state;
  visgrasp::robot::LinkStats link_stats;  // the robot's line (zero without one)
};
using SnapshotPtr = std::shared_ptr<const EngineSnapshot>;

// How the engine paces its ticks.
enum class Pace {
  RealTime,  // live sources tick when a frame arrives; simulated and file sources at frame rate
  Fast,      // as fast as possible (headless simulation, batch replays)
};

class Engine : public QObject {
  Q_OBJECT
 public:
  explicit Engine(QObject* parent = nullptr);
  ~Engine() override;

  // ---- Thread-safe (any thread): take effect at the next tick boundary. ----
  void setParams(const ParamSet& params);
  void setDesired(const DesiredFeatures& desired);
  // Emergency stop: zero velocity at once, latched until clearEmergencyStop().
  void emergencyStop();
  // Releases the e-stop into a hold: the robot stays at rest until start().
  void clearEmergencyStop();
  bool emergencyStopped() const { return estop_.load(); }
  // Holds the robot at rest (zero velocity every tick) until the operator's next start(): after
  // a link loss, a new robot session, an e-stop release or a fault nothing resumes by itself.
  void hold(const QString& reason);
  QString heldReason() const;
  // Headless runs only (visgrasp-cli run --auto-resume): a hold ends by itself once the link
  // streams fresh states and the robot reports no blocking fault.
  void setAutoResume(bool on) { auto_resume_.store(on); }
  // The newest snapshot (nullptr before the first tick).
  SnapshotPtr latest() const;
  // The desired features the source brought with it at the last open(): a scenario's captured
  // ones, a recorded run's (from its ticks); none for other sources.
  DesiredFeatures sourceDesired() const;
  ParamSet params() const;

 public slots:
  // ---- Engine thread (invoke with Qt::QueuedConnection from elsewhere). ----
  // Opens a source by URI (sim:SCENARIO, file:VIDEO, images:DIR, camera:N, gst:PIPELINE,
  // run:DIR) and the robot ("sim" = the simulated robot of a sim: source; "serial:DEVICE").
  // Emits failed(message) and returns false when either cannot be opened.
  // Every call counts as a new run (EngineSnapshot::run), whether it succeeds or not.
  bool open(const QString& source_uri, const QString& robot_uri, Pace pace = Pace::RealTime);
  void start();    // tick; the operator's Start: releases a hold
  void pause();    // stop ticking, robot stopped
  void stopRun();  // pause and close the recording
  void close();    // stop, release source and robot
  // Records into a run folder from the next tick on (false + failed() when it cannot).
  bool startRecording(const QString& dir);
  void stopRecording();
  // Runs ticks synchronously until the source ends, the outcome is final or `seconds` of
  // engine time have passed (headless `run`, tests). Returns the number of ticks.
  long runFor(double seconds);
  // One tick now (tests, stepping a paused replay).
  bool tickOnce();
  bool isRunning() const { return running_; }  // ticking (between start() and a stop)
  // The robot being driven (nullptr: none), e.g. for its line statistics.
  const Robot* robot() const { return robot_.get(); }

 signals:
  // Emitted at most once per tick, only when the previous snapshot was taken (latest()),
  // so a slow observer never queues snapshots up.
  void snapshotReady();
  void engineEvent(double time, const QString& kind, const QString& text);
  void failed(const QString& message);
  void finished(const QString& outcome);
  void held(const QString& reason);  // the robot is held (why): see hold()
  void stopped();                    // pause(), stopRun(), close() or the source ended
  // A recording started (into dir) or ended (stopRecording, close, or a write failure).
  void recordingChanged(bool recording, const QString& dir);
  // The robot's line as it goes, also while no tick runs (a paused run): its state
  // (SerialLink::stateName), decoded traffic, Hello, port errors and statistics.
  void linkStateChanged(const QString& state);
  void linkTraffic(const QString& line);
  void linkHello(const visgrasp::robot::HelloAck& hello);
  void linkPortError(const QString& message);
  void linkStats(const visgrasp::robot::LinkStats& stats);

 private:
  bool tick();

  // Pending changes (guarded by pending_mutex_), applied at the tick boundary.
  mutable std::mutex pending_mutex_;
  std::optional<ParamSet> pending_params_;
  std::optional<DesiredFeatures> pending_desired_;
  DesiredFeatures source_desired_;  // guarded by pending_mutex_
  ParamSet params_;                 // engine thread
  std::atomic<bool> estop_{false};
  std::atomic<bool> auto_resume_{false};
  mutable std::mutex hold_mutex_;
  QString held_;  // guarded by hold_mutex_
  mutable std::atomic<bool> snapshot_taken_{true};
  mutable std::mutex latest_mutex_;
  SnapshotPtr latest_;

  // Engine thread only.
  QTimer timer_;
  Pace pace_ = Pace::RealTime;
  QString source_uri_, robot_uri_;
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<runtime::FrameSource> source_;
  std::unique_ptr<runtime::FrameGrabber> grabber_;
  std::unique_ptr<runtime::Recorder> recorder_;
  const runtime::RunSource* replay_ = nullptr;  // source_ when it is a recorded run
  std::unique_ptr<SimSource> sim_;             // the scenario of a sim: source
  std::unique_ptr<FrameProvider> frames_;
  std::unique_ptr<Perceiver> perceiver_;
  std::unique_ptr<Arbiter> arbiter_;
  std::unique_ptr<ClosedLoop> loop_;
  double time_ = 0.0, dt_ = 1.0 / 30;
  long ticks_ = 0;
  long opens_ = 0;
  bool running_ = false;
  QString link_state_;  // the robot's link state, as its last linkStateChanged said
  Outcome last_outcome_ = Outcome::Running;
  double rate_t0_ = 0, interval_ema_ = 0;  // for the tick-rate estimate
};

}  // namespace visgrasp
