#include "runtime/serial_robot.h"

#include <cmath>
#include <numbers>

namespace visgrasp {

SerialRobot::SerialRobot(const QString& port, const ParamSet& params, QObject* parent)
    : Robot(parent), port_(port), params_(params), model_(RobotModel::fromParams(params)) {
  feedback_.link_ok = false;
  connect(&link_, &robot::SerialLink::stateReceived, this, &SerialRobot::onState);
  connect(&link_, &robot::SerialLink::linkStateChanged, this,
          [this](robot::LinkState s, const QString& name) {
            feedback_.link_ok = s == robot::LinkState::Streaming;
            emit linkStateChanged(name);
          });
  connect(&link_, &robot::SerialLink::portError, this, &Robot::problem);
  connect(&link_, &robot::SerialLink::errorReceived, this, [this](int code, const QString& text) {
    emit problem(tr("robot error %1: %2").arg(code).arg(text));
  });
}

SerialRobot::~SerialRobot() {
  link_.close();
}

bool SerialRobot::start(QString* /*error*/) {
  // Opening and the handshake are asynchronous; until the link streams, Safety holds the robot.
  link_.open(robot::LinkSettings::fromParams(params_, port_));
  return true;
}

void SerialRobot::send(const Command& u, bool close_gripper, quint32 seq) {
  seq_ = seq;
  // Gripper commands are idempotent: repeated every tick until the robot reports the gripper
  // moving or there, so a frame lost on the line only delays the action by one tick.
  const GripperState g = feedback_.gripper;
  const bool done = close_gripper ? g == GripperState::Closing || g == GripperState::Closed ||
                                        g == GripperState::Holding
                                  : g == GripperState::Opening || g == GripperState::Open;
  if (close_gripper != gripper_closed_ || !done) {
    gripper_closed_ = close_gripper;
    link_.sendGripper(close_gripper ? robot::GripperAction::Close : robot::GripperAction::Open,
                      seq);
  }
  link_.sendVelocity(u, seq);
}

void SerialRobot::stop() {
  link_.sendStop(seq_);
}

RobotFeedback SerialRobot::feedback() const {
  RobotFeedback fb = feedback_;
  fb.link_ok = fb.link_ok && have_state_;
  return fb;
}

double SerialRobot::robotTime() const {
  return robot_time_;
}

QString SerialRobot::describe() const {
  return tr("serial robot on %1").arg(port_);
}

void SerialRobot::onState(const robot::RobotState& s) {
  // Odometry from the wheel counts, as the simulated robot's (positive w: the left wheel faster).
  const double per_count = 2 * std::numbers::pi / model_.wheel_encoder_cpr * model_.wheel_radius;
  if (have_state_) {
    const double dl = double(s.left_ticks - last_ticks_[0]) * per_count;
    const double dr = double(s.right_ticks - last_ticks_[1]) * per_count;
    feedback_.odometry =
        integrateUnicycle(feedback_.odometry, 0.5 * (dl + dr), (dl - dr) / model_.wheel_base, 1.0);
    robot_time_ += double(std::uint32_t(s.time_us - last_time_us_)) * 1e-6;  // wraps
  } else {
    robot_time_ = double(s.time_us) * 1e-6;
  }
  last_ticks_[0] = s.left_ticks;
  last_ticks_[1] = s.right_ticks;
  last_time_us_ = s.time_us;
  have_state_ = true;
  feedback_.arm = {s.theta1, s.theta2};
  switch (s.gripper) {
    case robot::GripperState::Open:
      feedback_.gripper = GripperState::Open;
      break;
    case robot::GripperState::Closed:
      feedback_.gripper = GripperState::Closed;
      break;
    case robot::GripperState::Holding:
      feedback_.gripper = GripperState::Holding;
      break;
    case robot::GripperState::Moving:
      feedback_.gripper = gripper_closed_ ? GripperState::Closing : GripperState::Opening;
      break;
    case robot::GripperState::Unknown:
      feedback_.gripper = GripperState::Open;
      break;
  }
  feedback_.joint_fault =
      s.faults & (robot::kFaultMotor | robot::kFaultJointLimit | robot::kFaultEncoder);
  feedback_.ranges.clear();
  for (std::size_t i = 0; i < s.range_count; ++i)  // 0 = no echo: nothing in range
    feedback_.ranges.push_back(s.ranges[i] > 0 ? double(s.ranges[i]) : INFINITY);
}

}  // namespace visgrasp
