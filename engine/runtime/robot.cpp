#include "runtime/robot.h"

namespace visgrasp {

SimRobot::SimRobot(const WorldConfig& world, QObject* parent) : Robot(parent), world_(world) {}

bool SimRobot::start(QString* /*error*/) {
  emit linkStateChanged(tr("simulated"));
  return true;
}

void SimRobot::send(const Command& u, bool close_gripper, quint32 /*seq*/) {
  world_.command(u);
  world_.gripper(close_gripper);
}

void SimRobot::stop() { world_.command(Command::Zero()); }

RobotFeedback SimRobot::feedback() const {
  RobotFeedback fb;
  fb.arm = world_.sensors().arm;
  fb.odometry = world_.sensors().odometry;
  fb.gripper = world_.sensors().gripper;
  fb.joint_fault = world_.sensors().joint_fault;
  return fb;
}

void SimRobot::advance(double dt) { world_.step(dt); }

}  // namespace visgrasp
