#include "runtime/serial_robot.h"

#include <cmath>
#include <numbers>

namespace visgrasp {

namespace {
// Faults after which the robot may not move until they clear (level signals of the robot).
constexpr std::uint16_t kBlockingFaults = robot::kFaultEstop | robot::kFaultMotor |
                                          robot::kFaultJointLimit | robot::kFaultEncoder |
                                          robot::kFaultGripper;
}  // namespace

SerialRobot::SerialRobot(const QString& port, const ParamSet& params, QObject* parent)
    : Robot(parent),
      port_(port),
      params_(params),
      model_(RobotModel::fromParams(params)),
      link_(new robot::SerialLink) {
  feedback_.link_ok = false;
  link_->moveToThread(&thread_);
  thread_.setObjectName(QStringLiteral("visgrasp link"));
  // Signals from the link's thread arrive queued, in the order they were sent.
  connect(link_, &robot::SerialLink::stateReceived, this, &SerialRobot::onState);
  connect(link_, &robot::SerialLink::linkStateChanged, this, &SerialRobot::onLinkState);
  connect(link_, &robot::SerialLink::helloReceived, this,
          [this](const robot::HelloAck&, bool first) {
            // A new session: the robot's counters and clock may have restarted (a reboot), so
            // its first State is a new baseline; the odometry and the run's clock go on.
            have_state_ = false;
            faults_ = 0;
            if (!first)
              emit holdRequested(
                  tr("the robot's session restarted (a reboot or a new line): "
                     "press Start to resume"));
          });
  connect(link_, &robot::SerialLink::stateRefused, this, [this](const QString& why) {
    emit problem(tr("robot state refused: %1").arg(why));
    emit holdRequested(tr("robot state refused (%1): press Start to resume").arg(why));
  });
  connect(link_, &robot::SerialLink::sessionRefused, this, [this](const QString& why) {
    emit problem(why);
    emit holdRequested(why);
  });
  connect(link_, &robot::SerialLink::portError, this, &Robot::problem);
  // The line as it goes, for the window's link panel (the one connection to the robot).
  connect(link_, &robot::SerialLink::trafficLine, this, &Robot::lineTraffic);
  connect(link_, &robot::SerialLink::portError, this, &Robot::linePortError);
  connect(link_, &robot::SerialLink::statsChanged, this, &Robot::lineStats);
  connect(link_, &robot::SerialLink::helloReceived, this,
          [this](const robot::HelloAck& h, bool) { emit lineHello(h); });
  connect(link_, &robot::SerialLink::errorReceived, this, [this](int code, const QString& text) {
    if (code >= 1 && code <= 7)
      emit problem(tr("robot error %1: %2").arg(code).arg(text));
    else
      emit problem(tr("robot error %1 (unknown to this host): %2").arg(code).arg(text));
  });
  thread_.start();
}

SerialRobot::~SerialRobot() {
  robot::SerialLink* link = link_;
  QMetaObject::invokeMethod(
      link,
      [link] {
        link->close();  // writes a last Stop and waits (bounded) until it is on the line
        delete link;
      },
      Qt::BlockingQueuedConnection);
  thread_.quit();
  thread_.wait();
}

bool SerialRobot::start(QString* /*error*/) {
  // Opening and the handshake are asynchronous; until the link streams, Safety holds the robot.
  const robot::LinkSettings settings = robot::LinkSettings::fromParams(params_, port_);
  robot::SerialLink* link = link_;
  QMetaObject::invokeMethod(link, [link, settings] { link->open(settings); });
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
  const bool gripper = close_gripper != gripper_closed_ || !done;
  gripper_closed_ = close_gripper;
  robot::SerialLink* link = link_;
  const auto action = close_gripper ? robot::GripperAction::Close : robot::GripperAction::Open;
  QMetaObject::invokeMethod(link, [link, u, gripper, action, seq] {
    if (gripper) link->sendGripper(action, seq);
    link->sendVelocity(u, seq);
  });
}

void SerialRobot::stop() {
  robot::SerialLink* link = link_;
  const quint32 seq = seq_;
  QMetaObject::invokeMethod(link, [link, seq] { link->sendStop(seq); });
}

RobotFeedback SerialRobot::feedback() const {
  RobotFeedback fb = feedback_;
  // Only a fresh State counts: one older than the link watchdog means nothing is known.
  const robot::LinkSnapshot snap = link_->snapshot();
  const qint64 age_ns = robot::SerialLink::nowNs() - snap.robot_state_received_ns;
  const double watchdog_s = params_.get("link.watchdog_timeout");
  fb.link_ok = fb.link_ok && have_state_ && snap.robot && double(age_ns) * 1e-9 < watchdog_s;
  return fb;
}

double SerialRobot::robotTime() const {
  return robot_time_;
}

QString SerialRobot::describe() const {
  return tr("serial robot on %1").arg(port_);
}

QString SerialRobot::blockingFault() const {
  const std::uint16_t f = faults_ & kBlockingFaults;
  if (f & robot::kFaultEstop) return tr("the robot's E-stop is pressed");
  if (f & robot::kFaultMotor) return tr("robot motor fault");
  if (f & robot::kFaultEncoder) return tr("robot encoder fault");
  if (f & robot::kFaultJointLimit) return tr("a joint is at its limit");
  if (f & robot::kFaultGripper) return tr("the gripper did not reach its position");
  return {};
}

void SerialRobot::onLinkState(robot::LinkState s, const QString& name) {
  const bool streaming = s == robot::LinkState::Streaming;
  feedback_.link_ok = streaming;
  if (streaming && was_streaming_) {
    emit holdRequested(tr("link restored: press Start to resume"));
  } else if (!streaming && was_streaming_ && s != robot::LinkState::Closed &&
             s != robot::LinkState::Refused) {
    emit holdRequested(tr("robot link %1: the robot is stopped").arg(name));
  }
  if (streaming) was_streaming_ = true;
  emit linkStateChanged(name);
}

void SerialRobot::onFaults(std::uint16_t faults) {
  const std::uint16_t rising = faults & ~faults_;
  faults_ = faults;
  if (!rising) return;
  if (rising & robot::kFaultEstop) emit estopRequested(tr("robot E-stop pressed"));
  if (rising & (kBlockingFaults & ~robot::kFaultEstop))
    emit holdRequested(tr("%1: press Start when it is cleared").arg(blockingFault()));
  if (rising & robot::kFaultCommandTimeout)
    emit holdRequested(tr("the robot's watchdog stopped it (no command reached it for %1 ms): "
                          "press Start to resume")
                           .arg(std::lround(params_.get("link.robot_command_timeout") * 1000)));
  if (rising & robot::kFaultInvalidCommand)
    emit holdRequested(tr("the robot rejected a command: press Start to resume"));
  if (rising & robot::kFaultLowBattery) emit problem(tr("robot battery low"));
}

void SerialRobot::onState(const robot::RobotState& s) {
  // Odometry from the wheel counts, as the simulated robot's (positive w: the left wheel faster).
  // The first State of a session is the baseline: nothing jumps when a robot that rebooted
  // counts from zero again.
  const double per_count = 2 * std::numbers::pi / model_.wheel_encoder_cpr * model_.wheel_radius;
  if (have_state_) {
    const double dl =
        double(std::int32_t(std::uint32_t(s.left_ticks) - std::uint32_t(last_ticks_[0]))) *
        per_count;
    const double dr =
        double(std::int32_t(std::uint32_t(s.right_ticks) - std::uint32_t(last_ticks_[1]))) *
        per_count;
    feedback_.odometry =
        integrateUnicycle(feedback_.odometry, 0.5 * (dl + dr), (dl - dr) / model_.wheel_base, 1.0);
    robot_time_ += double(std::uint32_t(s.time_us - last_time_us_)) * 1e-6;  // wraps
  } else if (!have_time_) {
    robot_time_ = double(s.time_us) * 1e-6;
    have_time_ = true;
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
    default:  // Unknown, no gripper, or a state a newer robot knows and this host does not
      feedback_.gripper = GripperState::Open;
      break;
  }
  feedback_.joint_fault =
      s.faults & (robot::kFaultMotor | robot::kFaultJointLimit | robot::kFaultEncoder);
  onFaults(s.faults);
  feedback_.ranges.clear();
  for (std::size_t i = 0; i < s.range_count; ++i)  // 0 = no echo: nothing in range
    feedback_.ranges.push_back(s.ranges[i] > 0 ? double(s.ranges[i]) : INFINITY);
}

}  // namespace visgrasp
