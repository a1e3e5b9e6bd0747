#include "runtime/sim_firmware.h"

#include "control/kinematics.h"

namespace visgrasp {

namespace {
constexpr double kStep = 0.005;  // s, the world's integration step

// The robot's dimensions and speed limits for the firmware core, from the world's robot.
robot::EndpointSettings forRobot(robot::EndpointSettings s, const RobotModel& m) {
  s.wheel_radius = float(m.wheel_radius);
  s.wheel_base = float(m.wheel_base);
  const Eigen::Vector4d limits = speedLimits(m);
  for (int i = 0; i < 4; ++i) s.limits[std::size_t(i)] = float(limits[i]);
  return s;
}
}  // namespace

SimFirmware::SimFirmware(const WorldConfig& world, const robot::EndpointSettings& settings,
                         QObject* parent)
    : QObject(parent), endpoint_(forRobot(settings, world.robot)), world_(world) {
  using robot::RobotEndpoint;
  // The board's motor outputs drive the world: wheel speeds back to (v_B, w_B).
  connect(&endpoint_, &RobotEndpoint::motorsDriven, this,
          [this](float left, float right, float dtheta1, float dtheta2) {
            const RobotModel& m = world_.config().robot;
            const double l = double(left) * m.wheel_radius, r = double(right) * m.wheel_radius;
            applied_ = Command(0.5 * (l + r), (l - r) / m.wheel_base, dtheta1, dtheta2);
            world_.command(applied_);
          });
  connect(&endpoint_, &RobotEndpoint::gripperDriven, this,
          [this](bool close) { world_.gripper(close); });
  connect(&endpoint_, &RobotEndpoint::sessionOpened, this, &SimFirmware::onHello);
  physics_.setTimerType(Qt::PreciseTimer);
  connect(&physics_, &QTimer::timeout, this, &SimFirmware::step);
}

void SimFirmware::setHardwareFaults(std::uint16_t faults) {
  hardware_faults_ = faults;
  step();  // the core reads the E-stop input now
}

void SimFirmware::start() {
  step();
  physics_.start(int(kStep * 1000));
}

void SimFirmware::onHello(const robot::Hello& hello) {
  const bool new_host = session_nonce_ != hello.nonce;
  session_nonce_ = hello.nonce;
  if (!new_host || keep_world_) return;
  // The core stopped the motors already; the gripper opens with the new world, and the core
  // forgets its last gripper command with the restart.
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
  switch (s.gripper) {  // as the gripper's sensors see it (the core knows what it commanded)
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
