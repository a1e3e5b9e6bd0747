#include "runtime/sim_firmware.h"

namespace visgrasp {

namespace {
constexpr double kStep = 0.005;  // s, the world's integration step
}

SimFirmware::SimFirmware(const WorldConfig& world, const robot::EndpointSettings& settings,
                         QObject* parent)
    : QObject(parent), endpoint_(settings), world_(world) {
  using robot::RobotEndpoint;
  connect(&endpoint_, &RobotEndpoint::velocityApplied, this,
          [this](const robot::VelocityCommand& u) {
            applied_ = Command(u.v, u.w, u.dtheta1, u.dtheta2);
            if (hardware_faults_ & robot::kFaultEstop) applied_.setZero();
            world_.command(applied_);
          });
  connect(&endpoint_, &RobotEndpoint::motorsStopped, this,
          [this](robot::StopReason, std::uint32_t) {
            applied_.setZero();
            world_.command(applied_);
          });
  connect(&endpoint_, &RobotEndpoint::gripperCommanded, this,
          [this](robot::GripperAction a, std::uint32_t) {
            world_.gripper(a == robot::GripperAction::Close);
          });
  connect(&endpoint_, &RobotEndpoint::sessionOpened, this, &SimFirmware::onHello);
  physics_.setTimerType(Qt::PreciseTimer);
  connect(&physics_, &QTimer::timeout, this, &SimFirmware::step);
}

void SimFirmware::setHardwareFaults(std::uint16_t faults) {
  hardware_faults_ = faults;
  if (faults & robot::kFaultEstop) {
    applied_.setZero();
    world_.command(applied_);
  }
}

void SimFirmware::start() {
  step();
  physics_.start(int(kStep * 1000));
}

void SimFirmware::onHello(const robot::Hello& hello) {
  const bool new_host = session_nonce_ != hello.nonce;
  session_nonce_ = hello.nonce;
  if (!new_host || keep_world_) return;
  // The endpoint stopped the motors already; the gripper opens with the new world.
  world_ = World(WorldConfig(world_.config()));
  applied_.setZero();
  endpoint_.restartClock();
  step();  // the next State reports the start
}

void SimFirmware::step() {
  const double now = endpoint_.uptime();
  while (world_.time() + kStep <= now) world_.step(kStep);
  const RobotSensors& s = world_.sensors();
  robot::RobotState st;
  st.left_ticks = std::int32_t(s.wheel_counts[0]);
  st.right_ticks = std::int32_t(s.wheel_counts[1]);
  st.theta1 = float(s.arm.theta1);
  st.theta2 = float(s.arm.theta2);
  st.faults = (s.joint_fault ? robot::kFaultJointLimit : 0) | hardware_faults_;
  switch (s.gripper) {
    case GripperState::Open:
      st.gripper = robot::GripperState::Open;
      break;
    case GripperState::Closed:
      st.gripper = robot::GripperState::Closed;
      break;
    case GripperState::Holding:
      st.gripper = robot::GripperState::Holding;
      break;
    default:
      st.gripper = robot::GripperState::Moving;
      break;
  }
  endpoint_.setMeasuredState(st);
  if (silent_after_ > 0 && now > silent_after_) endpoint_.setSilent(true);
}

}  // namespace visgrasp
