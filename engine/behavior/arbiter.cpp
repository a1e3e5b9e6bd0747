#include "behavior/arbiter.h"

#include <algorithm>
#include <cmath>

// Marks the events' formats for lupdate (this library has no Qt; the window translates them).
#define QT_TRANSLATE_NOOP(context, text) text

namespace visgrasp {

namespace {
constexpr double kLatencyWindow = 2.0;  // s of commands kept: the largest latency measured
}  // namespace

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::Running:
      return QT_TRANSLATE_NOOP("visgrasp::events", "running");
    case Outcome::Reached:
      return QT_TRANSLATE_NOOP("visgrasp::events", "reached");
    case Outcome::Grasped:
      return QT_TRANSLATE_NOOP("visgrasp::events", "grasped");
    case Outcome::Missed:
      return QT_TRANSLATE_NOOP("visgrasp::events", "missed");
    case Outcome::GripperTimeout:
      return QT_TRANSLATE_NOOP("visgrasp::events", "gripper_timeout");
    case Outcome::TargetLost:
      return QT_TRANSLATE_NOOP("visgrasp::events", "target_lost");
    case Outcome::Stopped:
      return QT_TRANSLATE_NOOP("visgrasp::events", "stopped");
  }
  return "?";
}

std::string EventMessage::text() const {
  std::string out;
  for (const char* p = format; *p; ++p) {
    const size_t k = p[0] == '%' && p[1] >= '1' && p[1] <= '9' ? size_t(p[1] - '1') : args.size();
    if (k < args.size()) {
      out += args[k];
      ++p;
    } else {
      out += *p;
    }
  }
  return out;
}

const char* const kSwitchFormat = QT_TRANSLATE_NOOP("visgrasp::events", "%1 -> %2: %3");

std::string BehaviorEvent::text() const {
  if (kind != "switch") return message.text();
  return EventMessage(kSwitchFormat, {behaviorName(from), behaviorName(to), message.text()}).text();
}

BehaviorConfig BehaviorConfig::fromParams(const ParamSet& p) {
  BehaviorConfig c;
  c.far = LawConfig::fromParams(p, "far");
  c.near = LawConfig::fromParams(p, "near");
  c.far_threshold = p.get("far.threshold");
  c.near_threshold = p.get("near.threshold");
  c.near_enter_frames = p.getInt("behavior.near_enter_frames");
  c.near_exit_frames = p.getInt("behavior.near_exit_frames");
  c.lost_hold = p.get("behavior.lost_hold");
  c.search = p.getBool("behavior.search");
  c.search_rate = p.get("behavior.search_rate");
  c.stale_frame_age = p.get("behavior.stale_frame_age");
  c.latency = p.get("behavior.latency");
  c.avoid_distance = p.get("behavior.avoid_distance");
  c.avoid_turn = p.getChoice("behavior.avoid_mode") == "turn";
  c.avoid_turn_rate = p.get("behavior.avoid_turn_rate");
  c.grasp_distance = p.get("grasp.forward_distance");
  c.grasp_speed = p.get("grasp.forward_speed");
  c.grasp_timeout = p.get("grasp.close_timeout");
  c.track_moving = p.getBool("behavior.track_moving");
  c.track_filter = p.get("behavior.track_filter");
  c.target_id = p.getInt("behavior.target_id");
  return c;
}

Arbiter::Arbiter(const RobotModel& robot, const CameraModel& camera, const BehaviorConfig& config)
    : robot_(robot),
      camera_(camera),
      config_(config),
      far_(robot, camera, config.far),
      near_(robot, camera, config.near) {}

void Arbiter::setConfig(const BehaviorConfig& config) {
  config_ = config;
  far_.setConfig(config.far);
  near_.setConfig(config.near);
}

void Arbiter::setModels(const RobotModel& robot, const CameraModel& camera) {
  robot_ = robot;
  camera_ = camera;
  far_.setModels(robot, camera);
  near_.setModels(robot, camera);
}

void Arbiter::reset() {
  active_ = Behavior::Idle;
  outcome_ = Outcome::Running;
  near_seen_ = near_missed_ = 0;
  near_mode_ = false;
  have_last_ = have_last_robot_ = false;
  sent_.clear();
  grasp_closing_ = false;
  target_rate_.setZero();
  last_u_.setZero();
  far_.reset();
  near_.reset();
}

std::vector<BehaviorEvent> Arbiter::takeEvents() {
  std::vector<BehaviorEvent> out;
  out.swap(events_);
  return out;
}

void Arbiter::switchTo(Behavior b, double time, const EventMessage& reason) {
  if (b == active_) return;
  events_.push_back({time, "switch", reason, active_, b});
  if (b == Behavior::ApproachFar) far_.reset();
  if (b == Behavior::ApproachNear) near_.reset();
  active_ = b;
}

void Arbiter::note(double time, const char* kind, const EventMessage& message) {
  events_.push_back({time, kind, message, Behavior::Idle, Behavior::Idle});
}

Command Arbiter::sentMotion(double from, double to, double now) const {
  Command w = Command::Zero();
  for (size_t k = 0; k < sent_.size(); ++k) {
    const double a = std::max(sent_[k].first, from);
    const double b = std::min(k + 1 < sent_.size() ? sent_[k + 1].first : now, to);
    if (b > a) w += sent_[k].second * (b - a);
  }
  return w;
}

Decision Arbiter::approach(bool near, const Perception& seen, const RobotFeedback& robot,
                           double time, double dt) {
  Decision d;
  d.behavior = near ? Behavior::ApproachNear : Behavior::ApproachFar;
  const bool found = near ? seen.near_found : seen.far_found;
  const Eigen::Vector4d& measured = near ? seen.near : seen.far;
  d.desired = near ? desired_.near : desired_.far;
  d.tilt_desired = near ? desired_.near_tilt : desired_.far_tilt;
  IbvsController& law = near ? near_ : far_;

  // The robot's own motion since the last tick (more than dt after a lost frame), from its
  // encoders (for the target-motion estimate and the prediction).
  Command moved = Command::Zero();
  const double step = have_last_robot_ ? time - last_robot_time_ : dt;
  if (have_last_robot_ && step > 0) {
    const BasePose& a = last_robot_.odometry;
    const BasePose& b = robot.odometry;
    const double ds = std::hypot(b.x - a.x, b.z - a.z);
    const double fwd = std::sin(a.heading) * (b.x - a.x) + std::cos(a.heading) * (b.z - a.z);
    moved = Command((fwd >= 0 ? ds : -ds) / step, (b.heading - a.heading) / step,
                    (robot.arm.theta1 - last_robot_.arm.theta1) / step,
                    (robot.arm.theta2 - last_robot_.arm.theta2) / step);
  }

  Eigen::Vector4d f;
  Eigen::Vector2d z;
  if (found) {
    f = measured;
    z = near ? seen.near_depths : seen.far_depths;
    if (config_.track_moving && have_last_ && last_near_ == near &&
        time - last_seen_time_ < 2 * dt + 1e-9) {
      // Image motion the robot did not cause: measured change minus J * (measured robot motion).
      const auto fj =
          featureJacobian(robot_, camera_, last_robot_.arm, centerFeatures(last_features_, camera_),
                          last_depths_, law.config().model);
      // (With a latency the image shows the motion the commands made a latency ago.)
      const double span = time - last_seen_time_;
      const Command caused =
          config_.latency > 0
              ? Command(sentMotion(last_seen_time_ - config_.latency, time - config_.latency,
                                   time) /
                        span)
              : moved;
      const Eigen::Vector4d rate = (f - last_features_) / span - fj.J * caused;
      const double a = dt / (config_.track_filter + dt);
      if (rate.allFinite()) target_rate_ += a * (rate - target_rate_);
    } else if (!have_last_ || last_near_ != near) {
      target_rate_.setZero();
    }
    have_last_ = true;
    last_near_ = near;
    last_features_ = f;
    last_depths_ = z;
    last_seen_time_ = time;
  } else {
    // Lost: predict from the last features with the robot's measured motion and the target's.
    const auto fj =
        featureJacobian(robot_, camera_, robot.arm, centerFeatures(last_features_, camera_),
                        last_depths_, law.config().model);
    last_features_ += (fj.J * moved + target_rate_) * (step > 0 ? step : dt);
    f = last_features_;
    z = last_depths_;
    d.predicted = true;
  }
  ControlInput in;
  in.features = f;
  // The frame is behavior.latency old by the time this command acts: the commands still on
  // their way move the image on by J times their motion, a moving target by its rate times the
  // latency; the law servos from where the features will be (a Smith predictor; without it the
  // approach overshoots at the thesis's 7.5 frames/s).
  if (config_.latency > 0) {
    const auto fj = featureJacobian(robot_, camera_, robot.arm, centerFeatures(f, camera_), z,
                                    law.config().model);
    Eigen::Vector4d ahead = f + fj.J * sentMotion(time - config_.latency, time, time);
    if (config_.track_moving) ahead += target_rate_ * config_.latency;  // and the target's own
    if (ahead.allFinite()) in.features = ahead;
  }
  in.desired = d.desired;
  in.depths = z;
  in.arm = robot.arm;
  in.tilt_desired = d.tilt_desired;
  in.time = time;
  in.dt = dt;
  if (config_.track_moving) in.feedforward = target_rate_;
  d.control = law.step(in);
  d.u = d.control.u;
  d.features = f;
  d.depths = z;
  return d;
}

Decision Arbiter::tick(const Perception& seen_in, const RobotFeedback& robot,
                       const SafetyInputs& safety, double time, double dt) {
  Perception seen = seen_in;
  if (config_.target_id >= 0 && seen.id != config_.target_id)
    seen.far_found = seen.near_found = false;  // another (or an unidentified) target: not ours
  Decision d;
  auto finish = [&](Decision& out) {
    out.outcome = outcome_;
    out.behavior = active_;
    if (!out.u.allFinite()) out.u.setZero();
    last_u_ = out.u;
    last_robot_ = robot;
    last_robot_time_ = time;
    have_last_robot_ = true;
    sent_.emplace_back(time, out.u);
    while (!sent_.empty() && sent_.front().first <= time - kLatencyWindow) sent_.pop_front();
    return out;
  };

  // Safety: e-stop, link lost, joint fault, stale or missing frames: zero velocity.
  const char* unsafe = nullptr;
  if (safety.estop)
    unsafe = QT_TRANSLATE_NOOP("visgrasp::events", "emergency stop");
  else if (safety.held)
    unsafe = QT_TRANSLATE_NOOP("visgrasp::events", "held until Start");
  else if (!robot.link_ok)
    unsafe = QT_TRANSLATE_NOOP("visgrasp::events", "robot link lost");
  else if (robot.joint_fault)
    unsafe = QT_TRANSLATE_NOOP("visgrasp::events", "joint fault");
  else if (safety.frame_missing)
    unsafe = QT_TRANSLATE_NOOP("visgrasp::events", "no camera frame");
  else if (seen.frame_age > config_.stale_frame_age)
    unsafe = QT_TRANSLATE_NOOP("visgrasp::events", "stale camera frame");
  if (unsafe) {
    if (active_ != Behavior::Safety) note(time, "safety", {unsafe});
    switchTo(Behavior::Safety, time, {unsafe});
    d.close_gripper = grasp_closing_;
    return finish(d);
  }
  if (outcome_ != Outcome::Running) {
    switchTo(Behavior::Done, time, {outcomeName(outcome_)});
    d.close_gripper = outcome_ == Outcome::Grasped;
    return finish(d);
  }

  // Avoid: an obstacle closer than the threshold on a range sensor.
  if (config_.avoid_distance > 0 && active_ != Behavior::Grasp) {
    for (double r : robot.ranges) {
      if (std::isfinite(r) && r < config_.avoid_distance) {
        switchTo(Behavior::Avoid, time,
                 {QT_TRANSLATE_NOOP("visgrasp::events", "obstacle at %1 m"), {std::to_string(r)}});
        if (config_.avoid_turn) d.u = Command(0, config_.avoid_turn_rate, 0, 0);
        return finish(d);
      }
    }
  }

  // Grasp: drive forward by odometry, close, confirm. While the near features are in view the
  // near law keeps steering (yaw and arm), so a moving target stays between the jaws. With a
  // known latency the drive ends early by what the commands still on their way will drive.
  if (active_ == Behavior::Grasp) {
    const double odometry =
        std::hypot(robot.odometry.x - grasp_start_.x, robot.odometry.z - grasp_start_.z);
    // The latency, measured: when the odometry first shows the drive at its speed over a whole
    // tick (after less than half of it), it began odometry / v earlier (an acceleration ramp
    // makes that a little later: the drive then ends a few millimetres early); its first command went out at
    // grasp_drive_start_. Until then: while nothing moved, at least the time since that command;
    // else (moving all along, no onset to see) behavior.latency.
    const double speed = std::min(config_.grasp_speed, robot_.v_max);
    if (grasp_drive_start_ >= 0 && grasp_latency_ < 0 && have_last_robot_ &&
        time > last_robot_time_) {
      const BasePose& a = last_robot_.odometry;
      const double v = (std::sin(a.heading) * (robot.odometry.x - a.x) +
                        std::cos(a.heading) * (robot.odometry.z - a.z)) /
                       (time - last_robot_time_);
      if (v < 0.5 * speed) {
        grasp_was_still_ = true;
      } else if (grasp_was_still_ && v > 0.95 * speed) {  // at speed over the whole last tick
        const double began = time - odometry / speed;
        grasp_latency_ = std::max(0.0, began - grasp_drive_start_);
        note(time, "grasp",
             {QT_TRANSLATE_NOOP("visgrasp::events",
                                "the drive began %1 s after its command (the latency)"),
              {std::to_string(grasp_latency_)}});
      }
    }
    double latency = config_.latency;
    if (grasp_latency_ >= 0)
      latency = grasp_latency_;
    else if (grasp_drive_start_ >= 0 && odometry < 1e-3)
      latency = std::max(latency, time - grasp_drive_start_);
    // What the commands of the last `latency` s will still drive.
    const double on_the_way = sentMotion(time - latency, time, time)[0];
    Command steer = Command::Zero();
    if (seen.near_found) {
      const Decision n = approach(true, seen, robot, time, dt);
      steer = n.u;
      d.features = n.features;
      d.desired = n.desired;
      d.depths = n.depths;
      d.control = n.control;
      // The drive as the near features say (the can's depth since the grasp began: a target
      // that moves is followed, the odometry's errors do not count), else by the odometry since.
      const double depth = 0.5 * (seen.near_depths[0] + seen.near_depths[1]);
      if (std::isnan(grasp_depth_)) grasp_depth_ = depth;
      if (std::isfinite(depth)) {
        grasp_seen_driven_ = grasp_depth_ - depth;
        grasp_seen_odometry_ = odometry;
      }
    }
    const double driven = grasp_seen_driven_ + (odometry - grasp_seen_odometry_) + on_the_way;
    if (!grasp_closing_) {
      if (driven + 0.5 * speed * dt < config_.grasp_distance) {  // stop on the nearest tick
        d.u = Command(speed, steer[1], steer[2], steer[3]);
        if (grasp_drive_start_ < 0) grasp_drive_start_ = time;
        return finish(d);
      }
      grasp_closing_ = true;
      grasp_close_time_ = time;
      note(time, "grasp",
           {QT_TRANSLATE_NOOP("visgrasp::events", "drove %1 m: closing the gripper"),
            {std::to_string(driven)}});
    }
    d.close_gripper = true;
    d.u = Command(std::clamp(steer[0], 0.0, config_.grasp_speed), steer[1], steer[2], steer[3]);
    if (robot.gripper == GripperState::Holding) {
      d.u.setZero();
      outcome_ = Outcome::Grasped;
      note(time, "grasp",
           {QT_TRANSLATE_NOOP("visgrasp::events", "gripper closed on the target: grasped")});
    } else if (robot.gripper == GripperState::Closed) {
      outcome_ = Outcome::Missed;
      note(time, "grasp", {QT_TRANSLATE_NOOP("visgrasp::events", "gripper closed empty: missed")});
    } else if (time - grasp_close_time_ > config_.grasp_timeout) {
      outcome_ = Outcome::GripperTimeout;
      note(time, "grasp", {QT_TRANSLATE_NOOP("visgrasp::events", "gripper did not close in time")});
    }
    if (outcome_ != Outcome::Running) switchTo(Behavior::Done, time, {outcomeName(outcome_)});
    return finish(d);
  }

  // Approach_near suppresses Approach_far once near features are seen, with hysteresis.
  if (seen.near_found) {
    near_seen_ = std::min(near_seen_ + 1, 1 << 20);
    near_missed_ = 0;
  } else {
    near_missed_ = std::min(near_missed_ + 1, 1 << 20);
    near_seen_ = 0;
  }
  if (!near_mode_ && desired_.hasNear() && near_seen_ >= config_.near_enter_frames)
    near_mode_ = true;
  if (near_mode_ && near_missed_ >= config_.near_exit_frames && seen.far_found) near_mode_ = false;

  const bool found = near_mode_ ? seen.near_found : seen.far_found;
  const bool can_predict =
      have_last_ && last_near_ == near_mode_ && time - last_seen_time_ <= config_.lost_hold;
  const bool has_goal = near_mode_ ? desired_.hasNear() : desired_.hasFar();
  if (has_goal && (found || can_predict)) {
    const Behavior b = near_mode_ ? Behavior::ApproachNear : Behavior::ApproachFar;
    switchTo(b, time,
             near_mode_ ? EventMessage{QT_TRANSLATE_NOOP("visgrasp::events",
                                                         "near features seen for %1 frames"),
                                       {std::to_string(config_.near_enter_frames)}}
             : active_ == Behavior::ApproachNear
                 ? EventMessage{QT_TRANSLATE_NOOP("visgrasp::events", "near features lost")}
                 : EventMessage{QT_TRANSLATE_NOOP("visgrasp::events", "far features seen")});
    d = approach(near_mode_, seen, robot, time, dt);
    if (found && near_mode_ && d.control.error_norm1 < config_.near_threshold) {
      switchTo(
          Behavior::Grasp, time,
          {QT_TRANSLATE_NOOP("visgrasp::events", "near feature error %1 px under the threshold"),
           {std::to_string(d.control.error_norm1)}});
      grasp_start_ = robot.odometry;
      grasp_closing_ = false;
      grasp_drive_start_ = grasp_latency_ = -1;
      grasp_was_still_ = false;
      grasp_depth_ = 0.5 * (seen.near_depths[0] + seen.near_depths[1]);
      grasp_seen_driven_ = grasp_seen_odometry_ = 0;
      d.u = Command::Zero();
    } else if (found && !near_mode_ && !desired_.hasNear() &&
               d.control.error_norm1 < config_.far_threshold) {
      outcome_ = Outcome::Reached;
      note(time, "reached",
           {QT_TRANSLATE_NOOP("visgrasp::events",
                              "far feature error %1 px under the threshold; no near goal"),
            {std::to_string(d.control.error_norm1)}});
      switchTo(Behavior::Done, time, {QT_TRANSLATE_NOOP("visgrasp::events", "far goal reached")});
      d.u = Command::Zero();
    }
    return finish(d);
  }
  // Lost (or no goal): search, or stop.
  if (config_.search && has_goal) {
    if (have_last_)
      search_dir_ = last_features_[0] + last_features_[2] > 2 * camera_.cx ? 1.0 : -1.0;
    switchTo(Behavior::Search, time,
             {found ? QT_TRANSLATE_NOOP("visgrasp::events", "searching")
                    : QT_TRANSLATE_NOOP("visgrasp::events", "target not in view")});
    d.u = Command(0, search_dir_ * config_.search_rate, 0, 0);
  } else {
    const bool was_running = active_ == Behavior::ApproachFar || active_ == Behavior::ApproachNear;
    switchTo(Behavior::Idle, time,
             {has_goal ? QT_TRANSLATE_NOOP("visgrasp::events", "target not in view")
                       : QT_TRANSLATE_NOOP("visgrasp::events", "no desired features")});
    if (was_running)
      note(time, "lost",
           {QT_TRANSLATE_NOOP("visgrasp::events", "target lost after the prediction time")});
  }
  return finish(d);
}

}  // namespace visgrasp
