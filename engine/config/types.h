#pragma once
// The value types every layer shares (control, vision, sim, behaviour, robot, runtime): poses,
// the command, the arm's and the gripper's state and what a robot reports. Plain values only.
#include <Eigen/Core>
#include <vector>

namespace visgrasp {

// A rigid transform: p_parent = R * p_child + t.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  Pose operator*(const Pose& o) const { return {R * o.R, R * o.t + t}; }
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const { return R * p + t; }
  Pose inverse() const { return {R.transpose(), -R.transpose() * t}; }
  bool operator==(const Pose&) const = default;
};

// Planar pose of the base in {W}: position on the floor plane and heading (rotation about y,
// turning the forward axis z towards x). v_B moves it along (sin h, 0, cos h).
struct BasePose {
  double x = 0, z = 0, heading = 0;
};

struct ArmState {
  double theta1 = 0, theta2 = 0;                   // rad
  double tilt() const { return theta1 + theta2; }  // camera pitch, positive looks up
};

// Control vector u = [v_B, w_B, dtheta1, dtheta2] (m/s, rad/s, rad/s, rad/s).
using Command = Eigen::Vector4d;

enum class GripperState { Open, Closing, Closed, Holding, Opening };
// "open", "closing", "closed", "holding", "opening"
inline const char* gripperStateName(GripperState s) {
  switch (s) {
    case GripperState::Open:
      return "open";
    case GripperState::Closing:
      return "closing";
    case GripperState::Closed:
      return "closed";
    case GripperState::Holding:
      return "holding";
    case GripperState::Opening:
      return "opening";
  }
  return "?";
}

// What the robot reported (encoders, gripper, range sensors, link state).
struct RobotFeedback {
  ArmState arm;
  BasePose odometry;
  GripperState gripper = GripperState::Open;
  std::vector<double> ranges;  // m, front range sensors (empty: none)
  bool link_ok = true;
  bool joint_fault = false;
};

}  // namespace visgrasp
