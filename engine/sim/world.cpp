#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace visgrasp {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kHardStopMargin = 0.05;  // rad beyond the software bound

double slew(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}
}  // namespace

ArmState jointReading(const RobotModel& robot, const RobotModel& reading, const ArmState& arm) {
  auto one = [&](double angle) {
    const double counts = double(std::llround(angle / kTwoPi * robot.joint_encoder_cpr));
    return counts * kTwoPi / reading.joint_encoder_cpr;
  };
  return {one(arm.theta1), one(arm.theta2)};
}

BasePose integrateUnicycle(const BasePose& p, double v, double w, double t) {
  BasePose n = p;
  const double h = p.heading;
  if (std::abs(w * t) < 1e-9) {
    // Second-order series of the arc; exact to rounding for such small turns.
    const double hm = h + 0.5 * w * t;
    n.x += v * t * std::sin(hm);
    n.z += v * t * std::cos(hm);
  } else {
    const double r = v / w;
    n.x += r * (std::cos(h) - std::cos(h + w * t));
    n.z += r * (std::sin(h + w * t) - std::sin(h));
  }
  n.heading = h + w * t;
  return n;
}

World::World(const WorldConfig& config) : config_(config) {
  truth_.base = config.start_base;
  truth_.arm = config.start_arm;
  sensors_.odometry = config.start_base;
  step(0.0);  // encoders and sensors at the start state
}

void World::command(const Command& u) {
  command_ = u.allFinite() ? u : Command::Zero();
}

void World::gripper(bool close) {
  close_ = close;
}

TargetPlacement World::targetAt(double t) const {
  TargetPlacement p = config_.target_start;
  const TargetMotion& m = config_.motion;
  const double moving = std::max(0.0, t - m.start_time);
  switch (m.kind) {
    case TargetMotion::Kind::Static:
      break;
    case TargetMotion::Kind::Velocity:
      p.center_w.x() += m.velocity.x() * moving;
      p.center_w.z() += m.velocity.y() * moving;
      break;
    case TargetMotion::Kind::Path: {
      std::vector<Eigen::Vector2d> pts{{p.center_w.x(), p.center_w.z()}};
      pts.insert(pts.end(), m.path.begin(), m.path.end());
      if (m.loop) pts.push_back(pts.front());
      double length = 0;
      for (size_t i = 1; i < pts.size(); ++i) length += (pts[i] - pts[i - 1]).norm();
      double s = m.speed * moving;
      if (m.loop && length > 0) s = std::fmod(s, length);
      Eigen::Vector2d at = pts.back();
      for (size_t i = 1; i < pts.size(); ++i) {
        const double seg = (pts[i] - pts[i - 1]).norm();
        if (s <= seg && seg > 0) {
          at = pts[i - 1] + (pts[i] - pts[i - 1]) * (s / seg);
          break;
        }
        s -= seg;
      }
      p.center_w.x() = at.x();
      p.center_w.z() = at.y();
      break;
    }
  }
  return p;
}

TargetPlacement World::target() const {
  if (!holding_) return targetAt(time_);
  TargetPlacement p = config_.target_start;
  p.center_w = jawCenter() + baseInWorld(truth_.base).R * held_offset_;
  return p;
}

Pose World::cameraPose() const {
  return cameraInWorld(config_.robot, truth_.base, truth_.arm);
}

Eigen::Vector3d World::jawCenter() const {
  const Pose wMc = cameraPose();
  const Pose wMb = baseInWorld(truth_.base);
  const Eigen::Vector3d forward = wMb.R.col(2);  // horizontal forward of the base
  return wMc.t + forward * config_.gripper.reach + Eigen::Vector3d(0, config_.gripper.drop, 0);
}

void World::step(double dt) {
  const RobotModel& m = config_.robot;
  if (dt > 0) {
    // The command within the speed limits, scaled as a whole by its worst ratio (direction
    // kept, as the robot's firmware must: docs/protocol.md section 3, rule 4).
    Command u = command_;
    saturateCommand(u, speedLimits(m));
    // Base: reached within acceleration limits, then held constant over the step, so the
    // unicycle arc is exact.
    truth_.v = slew(truth_.v, u[0], m.v_accel_max * dt);
    truth_.w = slew(truth_.w, u[1], m.w_accel_max * dt);
    truth_.base = integrateUnicycle(truth_.base, truth_.v, truth_.w, dt);
    // Wheels (positive w turns the forward axis z towards x: the left wheel runs faster).
    truth_.wheel_left += (truth_.v + 0.5 * m.wheel_base * truth_.w) / m.wheel_radius * dt;
    truth_.wheel_right += (truth_.v - 0.5 * m.wheel_base * truth_.w) / m.wheel_radius * dt;

    // Joints: velocity servos with a first-order lag (exact discretisation) whose rate changes
    // by at most joint_accel_max (then at that constant acceleration over the step), hard stops
    // a little beyond the software bounds.
    auto joint = [&](double& angle, double& rate, double cmd, double lo, double hi) {
      const double tau = m.joint_time_constant;
      double next = cmd, moved = cmd * dt;
      if (tau > 0) {
        const double a = std::exp(-dt / tau);
        moved = cmd * dt + (rate - cmd) * tau * (1 - a);
        next = cmd + (rate - cmd) * a;
      }
      const double max_change = m.joint_accel_max * dt;
      if (std::abs(next - rate) > max_change) {
        next = rate + std::clamp(next - rate, -max_change, max_change);
        moved = 0.5 * (rate + next) * dt;
      }
      angle += moved;
      rate = next;
      if (angle > hi + kHardStopMargin || angle < lo - kHardStopMargin) {
        angle = std::clamp(angle, lo - kHardStopMargin, hi + kHardStopMargin);
        rate = 0;
        sensors_.joint_fault = true;
      }
    };
    joint(truth_.arm.theta1, truth_.dtheta1, u[2], m.theta1_min, m.theta1_max);
    joint(truth_.arm.theta2, truth_.dtheta2, u[3], m.theta2_min, m.theta2_max);

    // Gripper: moves at 1 / gripper_time per second; catches the can at the end of closing.
    const double rate = m.gripper_time > 0 ? dt / m.gripper_time : 1.0;
    const double before = gripper_progress_;
    gripper_progress_ = std::clamp(gripper_progress_ + (close_ ? rate : -rate), 0.0, 1.0);
    if (gripper_progress_ > 1.0 - 1e-9) gripper_progress_ = 1.0;  // summed steps round short
    if (gripper_progress_ < 1e-9) gripper_progress_ = 0.0;
    if (close_ && before < 1.0 && gripper_progress_ >= 1.0) {
      const TargetPlacement t = targetAt(time_ + dt);
      const Eigen::Vector3d jaw = jawCenter();
      const Eigen::Vector2d plan(t.center_w.x() - jaw.x(), t.center_w.z() - jaw.z());
      const double can_top = t.center_w.y() - config_.target.referenceBelowCanTop();
      const double can_bottom = can_top + config_.target.can_height;
      if (plan.norm() <= config_.gripper.capture_radius && jaw.y() >= can_top &&
          jaw.y() <= can_bottom) {
        holding_ = true;
        held_offset_ = baseInWorld(truth_.base).R.transpose() * (t.center_w - jaw);
      }
    }
    if (!close_) holding_ = false;
    time_ += dt;
  }

  // Encoders, quantised (the true counts per revolution); read with the reading model's; odometry
  // integrated from the count increments with its wheel radius and track.
  const RobotModel& r = config_.reading ? *config_.reading : m;
  auto counts = [](double angle, int cpr) {
    return static_cast<long long>(std::floor(angle / kTwoPi * cpr));
  };
  sensors_.wheel_counts[0] = counts(truth_.wheel_left, m.wheel_encoder_cpr);
  sensors_.wheel_counts[1] = counts(truth_.wheel_right, m.wheel_encoder_cpr);
  sensors_.joint_counts[0] = std::llround(truth_.arm.theta1 / kTwoPi * m.joint_encoder_cpr);
  sensors_.joint_counts[1] = std::llround(truth_.arm.theta2 / kTwoPi * m.joint_encoder_cpr);
  sensors_.arm = jointReading(m, r, truth_.arm);
  const double per_count = kTwoPi / r.wheel_encoder_cpr * r.wheel_radius;
  const double dl = double(sensors_.wheel_counts[0] - last_wheel_counts_[0]) * per_count;
  const double dr = double(sensors_.wheel_counts[1] - last_wheel_counts_[1]) * per_count;
  last_wheel_counts_[0] = sensors_.wheel_counts[0];
  last_wheel_counts_[1] = sensors_.wheel_counts[1];
  const double dpsi = (dl - dr) / r.wheel_base;
  sensors_.odometry = integrateUnicycle(sensors_.odometry, 0.5 * (dl + dr), dpsi, 1.0);

  if (holding_)
    sensors_.gripper = GripperState::Holding;
  else if (gripper_progress_ <= 0.0)
    sensors_.gripper = GripperState::Open;
  else if (gripper_progress_ >= 1.0)
    sensors_.gripper = GripperState::Closed;
  else
    sensors_.gripper = close_ ? GripperState::Closing : GripperState::Opening;
}

}  // namespace visgrasp
