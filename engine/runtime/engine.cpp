#include "runtime/engine.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QLoggingCategory>
#include <QMetaMethod>
#include <chrono>
#include <cmath>
#include <functional>
#include <random>

#include "behavior/closed_loop.h"
#include "runtime/frame_grabber.h"
#include "runtime/frame_source.h"
#include "runtime/recorder.h"
#include "runtime/robot.h"
#include "runtime/serial_robot.h"
#include "sim/sim_camera.h"

Q_LOGGING_CATEGORY(lcEngine, "visgrasp.engine")

namespace visgrasp {

// A sim: source: its scenario, the camera poses its rendered frames are taken from, and for a
// robot behind a serial port the scenario's target motion (that robot runs the world itself).
struct SimSource {
  Scenario scenario;
  std::unique_ptr<World> mirror;
  std::unique_ptr<PoseProvider> poses;
};

namespace {

// Camera poses from a function (the serial robot's reported pose, or none).
class FunctionPoses : public PoseProvider {
 public:
  explicit FunctionPoses(std::function<std::optional<CameraView>()> f) : f_(std::move(f)) {}
  std::optional<CameraView> view() const override { return f_(); }

 private:
  std::function<std::optional<CameraView>()> f_;
};

// A runtime frame source (file, images, recorded run) or a live camera's grabber as the loop's
// frame provider. Warnings and errors go to the callbacks (the engine's signals).
class SourceFrames : public FrameProvider {
 public:
  SourceFrames(runtime::FrameSource* source, runtime::FrameGrabber* grabber,
               std::function<void(const QString&)> warn, std::function<void(const QString&)> fail)
      : source_(source), grabber_(grabber), warn_(std::move(warn)), fail_(std::move(fail)) {}
  Result next(Frame& frame) override {
    QString error;
    std::optional<runtime::Frame> f;
    if (grabber_) {
      f = grabber_->takeNewest();
    } else if (source_) {
      f = source_->read(&error);
      for (const QString& w : source_->takeWarnings()) warn_(w);
    }
    if (!f || f->grey.empty()) {
      if (!error.isEmpty()) fail_(error);
      return grabber_ ? Result::NoFrame : Result::Ended;  // a live camera may only be late
    }
    frame.image = f->grey;
    return Result::Frame;
  }

 private:
  runtime::FrameSource* source_;
  runtime::FrameGrabber* grabber_;
  std::function<void(const QString&)> warn_, fail_;
};

// The tick's phases on the steady clock (detection and control times of the snapshot).
struct PhaseTimes : TickPhases {
  std::chrono::steady_clock::time_point framed_at, perceived_at, decided_at;
  void framed() override { framed_at = std::chrono::steady_clock::now(); }
  void perceived() override { perceived_at = std::chrono::steady_clock::now(); }
  void decided() override { decided_at = std::chrono::steady_clock::now(); }
};

double msBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

QString eventText(const BehaviorEvent& e) {
  auto tr = [](const char* s) { return QCoreApplication::translate("visgrasp::events", s); };
  QString reason = tr(e.message.format);
  for (const std::string& a : e.message.args) reason = reason.arg(QString::fromStdString(a));
  if (e.kind != "switch") return reason;
  return tr(kSwitchFormat).arg(tr(behaviorName(e.from)), tr(behaviorName(e.to)), reason);
}

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Engine::Engine(QObject* parent) : QObject(parent), timer_(this) {
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, [this] { tick(); });
}

Engine::~Engine() {
  close();
}

void Engine::setParams(const ParamSet& params) {
  std::lock_guard lock(pending_mutex_);
  pending_params_ = params;
}

void Engine::setDesired(const DesiredFeatures& desired) {
  std::lock_guard lock(pending_mutex_);
  pending_desired_ = desired;
}

DesiredFeatures Engine::sourceDesired() const {
  std::lock_guard lock(pending_mutex_);
  return source_desired_;
}

ParamSet Engine::params() const {
  std::lock_guard lock(pending_mutex_);
  return pending_params_ ? *pending_params_ : params_;
}

void Engine::emergencyStop() {
  estop_.store(true);
  // The shortest path to the robot: the engine thread handles it as soon as the current tick
  // ends, whatever the caller's thread is doing; the next ticks send zero while latched.
  QMetaObject::invokeMethod(
      this,
      [this] {
        if (robot_) robot_->stop();
        emit engineEvent(time_, "safety", tr("emergency stop"));
      },
      Qt::QueuedConnection);
}

void Engine::clearEmergencyStop() {
  if (!estop_.load()) return;
  hold(tr("emergency stop released: press Start to resume"));  // before the e-stop goes
  estop_.store(false);
}

void Engine::hold(const QString& reason) {
  {
    std::lock_guard lock(hold_mutex_);
    if (held_ == reason) return;
    held_ = reason;
  }
  QMetaObject::invokeMethod(
      this,
      [this, reason] {
        if (robot_) robot_->stop();
        emit engineEvent(time_, "safety", tr("held: %1").arg(reason));
        emit held(reason);
      },
      Qt::QueuedConnection);
}

QString Engine::heldReason() const {
  std::lock_guard lock(hold_mutex_);
  return held_;
}

SnapshotPtr Engine::latest() const {
  std::lock_guard lock(latest_mutex_);
  snapshot_taken_.store(true);
  return latest_;
}

bool Engine::open(const QString& source_uri, const QString& robot_uri, Pace pace) {
  close();
  ++opens_;
  pace_ = pace;
  source_uri_ = source_uri;
  robot_uri_ = robot_uri.isEmpty() ? QStringLiteral("sim") : robot_uri;
  QString error;
  DesiredFeatures desired;
  {
    std::lock_guard lock(pending_mutex_);
    if (pending_params_) params_ = *pending_params_;
    pending_params_.reset();
  }
  try {
    if (source_uri.startsWith("sim:")) {
      sim_ = std::make_unique<SimSource>();
      Scenario& sc = sim_->scenario;
      sc = loadScenario(source_uri.mid(4).toStdString());
      // Overrides the user set (GUI tuning) win over the scenario's own values.
      for (const auto& name : params_.modified()) {
        if (findParam(name)->type == ParamType::Text)
          sc.params.setFromText(name, params_.getText(name), "engine");
        else
          sc.params.set(name, params_.get(name), "engine");
      }
      finalizeScenario(sc);
      params_ = sc.params;
      dt_ = sc.dt();
      desired = scenarioDesired(sc);
      if (robot_uri_ == "sim") {
        auto sim_robot = std::make_unique<SimRobot>(sc.world, sc.params.get("world.latency"));
        sim_->poses = std::make_unique<WorldPoses>(sim_robot->world());
        robot_ = std::move(sim_robot);
      } else {
        sim_->mirror = std::make_unique<World>(sc.world);
      }
    } else {
      source_ = runtime::makeFrameSource(source_uri, &error);
      if (!source_ || !source_->open(&error)) {
        emit failed(tr("Cannot open the source %1: %2").arg(source_uri, error));
        close();
        return false;
      }
      dt_ = source_->frameRate() > 0 ? 1.0 / source_->frameRate() : 1.0 / 30;
      if (auto* run = dynamic_cast<runtime::RunSource*>(source_.get())) {
        // A recorded run's goals: the desired features its approach ticks servoed to.
        for (const TickRecord& r : run->recordedTicks()) {
          if (!r.desired.allFinite()) continue;
          if (r.behavior == Behavior::ApproachFar && !desired.hasFar())
            desired.far = r.desired, desired.far_tilt = r.tilt_desired;
          if (r.behavior == Behavior::ApproachNear && !desired.hasNear())
            desired.near = r.desired, desired.near_tilt = r.tilt_desired;
        }
        if (!std::isfinite(desired.far_tilt)) desired.far_tilt = 0;
        if (!std::isfinite(desired.near_tilt)) desired.near_tilt = 0;
      }
      if (source_->live()) {
        grabber_ = std::make_unique<runtime::FrameGrabber>(std::move(source_));
        connect(grabber_.get(), &runtime::FrameGrabber::frameReady, this, [this] {
          if (running_ && pace_ == Pace::RealTime) tick();
        });
        connect(grabber_.get(), &runtime::FrameGrabber::sourceError, this,
                [this](const QString& m) {
                  if (robot_) robot_->stop();
                  emit failed(tr("Camera: %1").arg(m));
                });
        if (!grabber_->start(&error)) {
          emit failed(tr("Cannot start the camera %1: %2").arg(source_uri, error));
          close();
          return false;
        }
      }
    }
  } catch (const ConfigError& e) {
    emit failed(QString::fromStdString(e.what()));
    close();
    return false;
  }
  if (robot_uri_.startsWith("serial:")) {
    auto serial = std::make_unique<SerialRobot>(robot_uri_.mid(7), params_);
    if (sim_) {
      serial->setStartPose(sim_->scenario.world.start_base);  // odometry in the scenario's {W}
      // The robot-sim runs the world; the camera is rendered here from the pose the robot
      // reports (odometry and joints) and the scenario's target at the robot's time.
      sim_->poses = std::make_unique<FunctionPoses>(
          [robot = serial.get(), sim = sim_.get()]() -> std::optional<CameraView> {
            const RobotFeedback fb = robot->feedback();
            CameraView v;
            v.wMc = cameraInWorld(sim->scenario.world.robot, fb.odometry, fb.arm);
            v.target = sim->mirror->targetAt(robot->robotTime());
            if (fb.gripper == GripperState::Holding)
              v.target.center_w = v.wMc.t + baseInWorld(fb.odometry).R.col(2) *
                                                sim->scenario.params.get("sim.gripper_reach");
            return v;
          });
    }
    robot_ = std::move(serial);
    pace_ = Pace::RealTime;  // a real robot keeps its own time
  }
  if (sim_ && !sim_->poses)  // no robot carries the camera: no frames
    sim_->poses = std::make_unique<FunctionPoses>([] { return std::optional<CameraView>(); });
  if (!robot_ && robot_uri_ != "none" && robot_uri_ != "sim") {
    emit failed(tr("Unknown robot '%1' (use sim, serial:DEVICE or none)").arg(robot_uri_));
    close();
    return false;
  }
  if (robot_) {
    connect(robot_.get(), &Robot::problem, this,
            [this](const QString& m) { emit engineEvent(time_, "robot", m); });
    connect(robot_.get(), &Robot::holdRequested, this, &Engine::hold);
    connect(robot_.get(), &Robot::estopRequested, this, [this](const QString& why) {
      estop_.store(true);
      if (robot_) robot_->stop();
      emit engineEvent(time_, "safety", why);
    });
    const bool has_line = robot_uri_.startsWith("serial:");
    connect(robot_.get(), &Robot::linkStateChanged, this, [this, has_line](const QString& state) {
      if (has_line && state != link_state_)
        emit engineEvent(time_, "link", tr("robot link %1").arg(state));
      link_state_ = state;
      emit linkStateChanged(state);
    });
    // The decoded traffic is formatted frame by frame: only for a listener (the window).
    if (isSignalConnected(QMetaMethod::fromSignal(&Engine::linkTraffic)))
      connect(robot_.get(), &Robot::lineTraffic, this, &Engine::linkTraffic);
    connect(robot_.get(), &Robot::lineHello, this, &Engine::linkHello);
    connect(robot_.get(), &Robot::linePortError, this, &Engine::linkPortError);
    connect(robot_.get(), &Robot::lineStats, this, &Engine::linkStats);
    if (!robot_->start(&error)) {
      emit failed(tr("Cannot start the robot %1: %2").arg(robot_uri_, error));
      close();
      return false;
    }
  }
  {
    std::lock_guard lock(pending_mutex_);
    source_desired_ = desired;
    if (pending_desired_) desired = *pending_desired_;
    pending_desired_.reset();
  }
  if (sim_) {
    SimRig rig = makeSimRig(sim_->scenario, *sim_->poses, true);  // frames for display too
    frames_ = std::move(rig.frames);
    perceiver_ = std::move(rig.perceiver);
  } else {
    replay_ = dynamic_cast<const runtime::RunSource*>(source_.get());
    frames_ = std::make_unique<SourceFrames>(
        source_.get(), grabber_.get(),
        [this](const QString& w) { emit engineEvent(time_, "source", w); },
        [this](const QString& e) { emit failed(tr("Source: %1").arg(e)); });
    perceiver_ = std::make_unique<DetectorPerceiver>(params_);
  }
  arbiter_ = std::make_unique<Arbiter>(RobotModel::fromParams(params_),
                                       CameraModel::fromParams(params_),
                                       BehaviorConfig::fromParams(params_));
  arbiter_->setDesired(desired);
  loop_ = std::make_unique<ClosedLoop>(*frames_, *perceiver_, robot_.get(), *arbiter_);
  time_ = 0;
  ticks_ = 0;
  last_outcome_ = Outcome::Running;
  timer_.setInterval(pace_ == Pace::Fast ? 0 : int(std::lround(dt_ * 1000)));
  qCInfo(lcEngine) << "opened" << source_uri << "robot" << robot_uri_ << "dt" << dt_;
  return true;
}

void Engine::start() {
  if (!arbiter_) return;
  const QString fault = robot_ ? robot_->blockingFault() : QString();
  if (fault.isEmpty()) {
    std::lock_guard lock(hold_mutex_);
    held_.clear();
  } else {
    hold(tr("cannot start: %1").arg(fault));
  }
  running_ = true;
  if (!grabber_ || pace_ == Pace::Fast) timer_.start();
}

void Engine::pause() {
  const bool was_running = running_;
  running_ = false;
  timer_.stop();
  if (robot_) robot_->stop();
  if (was_running) emit stopped();
}

void Engine::stopRun() {
  pause();
  stopRecording();
}

void Engine::close() {
  stopRun();
  if (robot_) robot_->disconnect(this);  // no events from a robot being closed
  if (grabber_) grabber_->stop();
  loop_.reset();
  arbiter_.reset();
  perceiver_.reset();
  frames_.reset();
  replay_ = nullptr;
  grabber_.reset();
  source_.reset();
  sim_.reset();
  robot_.reset();
  link_state_.clear();
}

bool Engine::startRecording(const QString& dir) {
  runtime::RunInfo info;
  info.source = source_uri_;
  info.robot = robot_uri_;
  info.frame_rate = 1.0 / dt_;
  if (sim_) info.scenario = QString::fromStdString(sim_->scenario.name);
  try {
    recorder_ = std::make_unique<runtime::Recorder>(dir, info, params_);
  } catch (const std::exception& e) {
    emit failed(tr("Cannot record into %1: %2").arg(dir, QString::fromStdString(e.what())));
    recorder_.reset();
    return false;
  }
  emit recordingChanged(true, dir);
  return true;
}

void Engine::stopRecording() {
  if (!recorder_) return;
  QString error;
  if (!recorder_->stop(&error)) emit failed(tr("Recording: %1").arg(error));
  recorder_.reset();
  emit recordingChanged(false, {});
}

long Engine::runFor(double seconds) {
  if (!arbiter_) return 0;
  if (pace_ == Pace::RealTime) {
    // A real robot: tick on the timer, with the event loop running for the link.
    QEventLoop loop;
    const long first = ticks_;
    QTimer deadline;
    deadline.setSingleShot(true);
    connect(&deadline, &QTimer::timeout, &loop, &QEventLoop::quit);
    connect(this, &Engine::finished, &loop, &QEventLoop::quit);
    connect(this, &Engine::stopped, &loop, &QEventLoop::quit);
    deadline.start(int(seconds * 1000));
    start();
    loop.exec();
    pause();
    return ticks_ - first;
  }
  running_ = true;
  long n = 0;
  while (running_ && time_ < seconds - 1e-9 && last_outcome_ == Outcome::Running) {
    if (!tick()) break;
    ++n;
    // Signals (a stop, a termination request) reach a run that is faster than real time too.
    QCoreApplication::processEvents();
  }
  if (robot_) robot_->stop();
  return n;
}

bool Engine::tickOnce() {
  return arbiter_ && tick();
}

bool Engine::tick() {
  const auto t0 = std::chrono::steady_clock::now();
  // Tick boundary: parameters and desired features change here, atomically.
  {
    std::lock_guard lock(pending_mutex_);
    if (pending_params_) {
      params_ = *pending_params_;
      pending_params_.reset();
      arbiter_->setConfig(BehaviorConfig::fromParams(params_));
      arbiter_->setModels(RobotModel::fromParams(params_), CameraModel::fromParams(params_));
      perceiver_->setParams(params_);
    }
    if (pending_desired_) {
      arbiter_->setDesired(*pending_desired_);
      pending_desired_.reset();
    }
  }
  auto snap = std::make_shared<EngineSnapshot>();
  SafetyInputs safety;
  safety.estop = estop_.load();
  if (auto_resume_.load() && robot_ && robot_->feedback().link_ok &&
      robot_->blockingFault().isEmpty() && !safety.estop) {
    std::lock_guard lock(hold_mutex_);
    if (!held_.isEmpty()) emit engineEvent(time_, "safety", tr("resumed (--auto-resume)"));
    held_.clear();
  }
  const QString held = heldReason();
  safety.held = !held.isEmpty();
  std::optional<RobotFeedback> recorded;
  if (replay_ && !robot_) {
    // Replaying a run without a robot: the recorded joint states stand in for the encoders.
    recorded.emplace();
    const auto& rec = replay_->recordedTicks();
    if (ticks_ < long(rec.size())) {
      recorded->arm = rec[size_t(ticks_)].arm;
      recorded->odometry = rec[size_t(ticks_)].base;
    }
  }
  PhaseTimes phases;
  TickResult t = loop_->tick(safety, time_, dt_, ticks_, recorded, &phases);
  if (t.frame_result == FrameProvider::Result::Ended) {
    // The source ended (or failed): stop the robot and the run.
    if (robot_) robot_->stop();
    const bool was_running = running_;
    running_ = false;
    timer_.stop();
    emit finished(tr("source ended"));
    if (was_running) emit stopped();
    return false;
  }
  if (t.frame_result == FrameProvider::Result::Dropped) {
    // A simulated frame lost on the way (world.frame_drop): no tick, the robot went on.
    ++ticks_;
    time_ += dt_;
    return true;
  }
  const bool have_frame = t.frame_result == FrameProvider::Result::Frame;
  snap->frame = t.frame.image;
  snap->truth = t.frame.truth;
  if (have_frame) snap->detection = perceiver_->detection();
  snap->detect_ms = msBetween(phases.framed_at, phases.perceived_at);
  snap->control_ms = msBetween(phases.perceived_at, phases.decided_at);
  snap->record = t.record;
  snap->desired = arbiter_->desired();
  snap->camera = perceiver_->camera();
  snap->lens = perceiver_->lens();
  snap->events = std::move(t.events);
  for (const auto& e : snap->events)
    emit engineEvent(e.time, QString::fromStdString(e.kind), eventText(e));

  if (recorder_) {
    QString error;
    runtime::Frame f{snap->frame, ticks_, time_};
    if (!recorder_->record(f, snap->record, &error)) {
      emit failed(tr("Recording stopped: %1").arg(error));
      recorder_.reset();
      emit recordingChanged(false, {});
    } else {
      for (const auto& e : snap->events)
        recorder_->event(e.time, QString::fromStdString(e.kind), QString::fromStdString(e.text()));
    }
  }
  snap->run = opens_;
  snap->tick = ticks_;
  snap->tick_ms = msSince(t0);
  snap->latency_ms = snap->tick_ms + t.frame.age * 1000;
  snap->frames_dropped = grabber_ ? grabber_->dropped() : 0;
  {
    static thread_local QElapsedTimer wall;
    if (!wall.isValid()) wall.start();
    const double now = wall.nsecsElapsed() * 1e-9;
    const double interval = now - rate_t0_;
    rate_t0_ = now;
    // Rate from a smoothed interval (smoothing the interval, not its inverse, is unbiased).
    interval_ema_ = interval_ema_ > 0 ? 0.9 * interval_ema_ + 0.1 * interval : interval;
    snap->tick_rate = interval_ema_ > 0 ? 1.0 / interval_ema_ : 0;
    snap->frame_rate = snap->tick_rate;
  }
  snap->recording = recorder_ != nullptr;
  snap->running = running_;
  snap->estop = estop_.load();
  snap->held = held;
  snap->source = source_uri_;
  snap->robot = robot_ ? robot_->describe() : tr("no robot");
  snap->link_state = link_state_;
  if (robot_) snap->link_stats = robot_->linkStats();
  {
    std::lock_guard lock(latest_mutex_);
    latest_ = std::move(snap);
  }
  ++ticks_;
  time_ += dt_;
  const Outcome outcome = t.decision.outcome;
  if (outcome != Outcome::Running && last_outcome_ == Outcome::Running) {
    last_outcome_ = outcome;
    if (robot_) robot_->stop();
    emit finished(QString::fromLatin1(outcomeName(outcome)));
  }
  if (snapshot_taken_.exchange(false)) emit snapshotReady();
  return true;
}

}  // namespace visgrasp
