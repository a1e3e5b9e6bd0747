#include "runtime/engine.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QLoggingCategory>
#include <chrono>
#include <cmath>
#include <random>

#include "behavior/tick_core.h"
#include "runtime/frame_grabber.h"
#include "runtime/frame_source.h"
#include "runtime/recorder.h"
#include "runtime/robot.h"
#include "runtime/serial_robot.h"
#include "sim/render.h"
#include "sim/scenario.h"

Q_LOGGING_CATEGORY(lcEngine, "visgrasp.engine")

namespace visgrasp {

// The simulator as a frame source: renders the simulated robot's current view of its world.
struct SimCamera {
  Scenario scenario;
  RenderScene scene;
  RenderOptions options;
  std::mt19937 rng;
  Renderer renderer;
  Pose previous;
  bool has_previous = false;
  std::unique_ptr<World> mirror;  // the scenario's target motion, for a robot behind a serial port
};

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
      sim_ = std::make_unique<SimCamera>();
      Scenario& sc = sim_->scenario;
      sc = loadScenario(source_uri.mid(4).toStdString());
      // Overrides the user set (GUI tuning) win over the scenario's own values.
      for (const auto& name : params_.modified()) sc.params.set(name, params_.get(name), "engine");
      finalizeScenario(sc);
      params_ = sc.params;
      sim_->rng.seed(sc.seed);
      const TargetPlacement& p = sc.world.target_start;
      sim_->scene = makeRenderScene(sc.params, sc.world.target, p.center_w.x(), p.center_w.z(),
                                    p.yaw, sc.support_y);
      sim_->options = RenderOptions::fromParams(sc.params);
      dt_ = sc.dt();
      if (sc.far.enabled) desired.far = sc.far.features, desired.far_tilt = sc.far.tilt;
      if (sc.near.enabled) desired.near = sc.near.features, desired.near_tilt = sc.near.tilt;
      if (robot_uri_ == "sim") {
        robot_ = std::make_unique<SimRobot>(sc.world);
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
    if (sim_)
      serial->setStartPose(sim_->scenario.world.start_base);  // odometry in the scenario's {W}
    robot_ = std::move(serial);
    pace_ = Pace::RealTime;  // a real robot keeps its own time
  }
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
    });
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
  camera_ = CameraModel::fromParams(params_);
  depth_mode_ = params_.getChoice("sim.depth");
  const RobotModel model = RobotModel::fromParams(params_);
  arbiter_ = std::make_unique<Arbiter>(model, camera_, BehaviorConfig::fromParams(params_));
  arbiter_->setDesired(desired);
  vision::DetectorConfig dc = vision::DetectorConfig::fromParams(params_);
  if (sim_) {
    TargetFamily family;
    family.targets.push_back(sim_->scenario.world.target);
    dc.family = family;
  }
  detector_ = std::make_unique<vision::Detector>(dc);
  time_ = 0;
  ticks_ = 0;
  seq_ = 0;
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
  grabber_.reset();
  source_.reset();
  robot_.reset();
  link_state_.clear();
  sim_.reset();
  arbiter_.reset();
  detector_.reset();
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

bool Engine::nextFrame(cv::Mat& frame, std::optional<TargetTruth>& truth, double& age_s) {
  age_s = 0;
  if (sim_) {
    Pose wMc;
    TargetPlacement target;
    if (auto* sim_robot = dynamic_cast<SimRobot*>(robot_.get())) {
      wMc = sim_robot->world().cameraPose();
      target = sim_robot->world().target();
    } else if (auto* serial = dynamic_cast<SerialRobot*>(robot_.get()); serial && sim_->mirror) {
      // The robot-sim runs the world; the camera is rendered here from the pose the robot reports
      // (odometry and joints) and the scenario's target at the robot's time.
      const RobotFeedback fb = serial->feedback();
      wMc = cameraInWorld(sim_->scenario.world.robot, fb.odometry, fb.arm);
      target = sim_->mirror->targetAt(serial->robotTime());
      if (fb.gripper == GripperState::Holding)
        target.center_w = wMc.t + baseInWorld(fb.odometry).R.col(2) *
                                      sim_->scenario.params.get("sim.gripper_reach");
    } else {
      return false;
    }
    sim_->scene.placement = target;
    const bool blur = sim_->options.blur_samples > 1 && sim_->has_previous;
    sim_->renderer.render(sim_->scene, camera_, wMc, sim_->options, sim_->rng, frame,
                          blur ? &sim_->previous : nullptr);
    sim_->previous = wMc;
    sim_->has_previous = true;
    truth = targetTruth(sim_->scenario.world.target, target, wMc, camera_);
    return true;
  }
  QString error;
  std::optional<runtime::Frame> f;
  if (grabber_) {
    f = grabber_->takeNewest();
  } else if (source_) {
    f = source_->read(&error);
    for (const QString& w : source_->takeWarnings()) emit engineEvent(time_, "source", w);
  }
  if (!f) {
    if (!error.isEmpty()) emit failed(tr("Source: %1").arg(error));
    return false;
  }
  frame = f->grey;
  return !frame.empty();
}

bool Engine::tick() {
  const auto t0 = std::chrono::steady_clock::now();
  // Tick boundary: parameters and desired features change here, atomically.
  {
    std::lock_guard lock(pending_mutex_);
    if (pending_params_) {
      params_ = *pending_params_;
      pending_params_.reset();
      depth_mode_ = params_.getChoice("sim.depth");
      arbiter_->setConfig(BehaviorConfig::fromParams(params_));
      vision::DetectorConfig dc = vision::DetectorConfig::fromParams(params_);
      dc.family = detector_->config().family;
      detector_->setConfig(dc);
    }
    if (pending_desired_) {
      arbiter_->setDesired(*pending_desired_);
      pending_desired_.reset();
    }
  }
  auto snap = std::make_shared<EngineSnapshot>();
  double age = 0;
  const bool have_frame = nextFrame(snap->frame, snap->truth, age);
  if (!have_frame && !grabber_) {
    // The source ended (or failed): stop the robot and the run.
    if (robot_) robot_->stop();
    const bool was_running = running_;
    running_ = false;
    timer_.stop();
    emit finished(tr("source ended"));
    if (was_running) emit stopped();
    return false;
  }
  RobotFeedback fb;
  if (robot_) fb = robot_->feedback();
  if (auto* run = dynamic_cast<runtime::RunSource*>(source_.get()); run && !robot_) {
    // Replaying a run without a robot: the recorded joint states stand in for the encoders.
    const auto& rec = run->recordedTicks();
    if (ticks_ < long(rec.size())) {
      fb.arm = rec[size_t(ticks_)].arm;
      fb.odometry = rec[size_t(ticks_)].base;
    }
  }
  const auto t_detect = std::chrono::steady_clock::now();
  detector_->setCameraTilt(fb.arm.tilt(), 0.0);  // the encoders' camera pitch, for the depths
  if (have_frame) snap->detection = detector_->detect(snap->frame);
  snap->detect_ms = msSince(t_detect);

  const TargetTruth* truth = snap->truth ? &*snap->truth : nullptr;
  Perception seen = perceptionFromDetection(snap->detection, depth_mode_, truth);
  seen.frame_age = age;
  SafetyInputs safety;
  safety.estop = estop_.load();
  if (auto_resume_.load() && robot_ && fb.link_ok && robot_->blockingFault().isEmpty() &&
      !safety.estop) {
    std::lock_guard lock(hold_mutex_);
    if (!held_.isEmpty()) emit engineEvent(time_, "safety", tr("resumed (--auto-resume)"));
    held_.clear();
  }
  const QString held = heldReason();
  safety.held = !held.isEmpty();
  safety.frame_missing = !have_frame;
  const auto t_control = std::chrono::steady_clock::now();
  const Decision d = arbiter_->tick(seen, fb, safety, time_, dt_);
  snap->control_ms = msSince(t_control);
  if (robot_) {
    if (safety.estop || safety.held)
      robot_->stop();
    else
      robot_->send(d.u, d.close_gripper, ++seq_);
  }
  snap->record = makeTickRecord(time_, ticks_, seen, d, fb, truth);
  if (safety.estop || safety.held) snap->record.u.setZero();
  if (sim_) {
    if (auto* sim_robot = dynamic_cast<SimRobot*>(robot_.get()))
      snap->record.base = sim_robot->world().truth().base;
  }
  snap->desired = arbiter_->desired();
  snap->camera = detector_->config().camera;
  snap->lens = detector_->config().lens;
  snap->events = arbiter_->takeEvents();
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
  if (robot_) robot_->advance(dt_);

  snap->run = opens_;
  snap->tick = ticks_;
  snap->tick_ms = msSince(t0);
  snap->latency_ms = snap->tick_ms + age * 1000;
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
  const Outcome outcome = d.outcome;
  if (outcome != Outcome::Running && last_outcome_ == Outcome::Running) {
    last_outcome_ = outcome;
    if (robot_) robot_->stop();
    emit finished(QString::fromLatin1(outcomeName(outcome)));
  }
  if (snapshot_taken_.exchange(false)) emit snapshotReady();
  return true;
}

}  // namespace visgrasp
