#pragma once
// The value types every layer shares (control, vision, sim, behaviour, robot, runtime): poses,
// the command, the arm's and the gripper's state, what a robot reports and a simulated frame's
// ground truth (sim/target_truth.h computes it). Plain values only.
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

// One ground-truth image point.
struct TruthPoint {
  Eigen::Vector2d px = Eigen::Vector2d::Zero();   // pixel, origin at the top-left pixel's centre
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero();  // the 3-D point in {W}
  double phi = 0.0;                               // its angle on the cylinder (rad)
  double depth = 0.0;                             // z in {C}, m
  bool in_front = false;                          // depth > kMinDepth (sim/target_truth.h)
  bool in_image = false;    // px inside [-0.5, width - 0.5] x [-0.5, height - 0.5]
  bool unoccluded = false;  // not hidden by the target itself (false: no silhouette exists)
  bool visible() const { return in_front && in_image && unoccluded; }
};

// The four corners of a box on the cylinder (the whole pattern, or the bar V3).
struct CornerSet {
  TruthPoint tl, tr, bl, br;
  bool allVisible() const { return tl.visible() && tr.visible() && bl.visible() && br.visible(); }
  // The thesis's two-point feature [u_tl v_tl u_br v_br] (pixels, origin top-left) and depths.
  Eigen::Vector4d tlbr() const { return {tl.px.x(), tl.px.y(), br.px.x(), br.px.y()}; }
  Eigen::Vector2d depths() const { return {tl.depth, br.depth}; }
};

// Ground truth for one camera pose (sim/target_truth.h: targetTruth).
struct TargetTruth {
  bool valid = false;          // inputs finite and the camera outside the cylinder (in plan view)
  CornerSet far;               // pattern box: top of V1 and bottom of V5
  CornerSet near;              // bar V3: its top and bottom
  double distance = 0.0;       // camera centre to the reference point, m
  double axis_distance = 0.0;  // camera centre to the axis in plan view (D), m
  double center_depth = 0.0;   // z of the reference point in {C}, m
};

}  // namespace visgrasp
