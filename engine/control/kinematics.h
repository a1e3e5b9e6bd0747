#pragma once
// Forward kinematics and Jacobians of the mobile manipulator (thesis ch. 2, docs/control.md).
//
// Frames (all right-handed, y pointing down):
//  {W} world: the base frame at the start of a run, origin on the shoulder axis.
//  {B} base: x lateral (right), y down, z forward; moves with the robot, origin on the shoulder.
//  {C} camera: x right, y down, z along the optical axis.
// Names follow ViSP: bMc is the pose of {C} in {B} (p_b = bRc p_c + btc), cJi the image
// Jacobian, bJr the robot Jacobian (2.25), cVb the twist transform from {B} to {C}.
#include <Eigen/Core>
#include <optional>

#include "config/models.h"
#include "config/types.h"

namespace visgrasp {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix64 = Eigen::Matrix<double, 6, 4>;
using Matrix46 = Eigen::Matrix<double, 4, 6>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The robot's speed limits in the order of Command: (v_max, w_max, dtheta1_max, dtheta2_max).
Eigen::Vector4d speedLimits(const RobotModel& m);
// Saturation by the worst ratio (as ViSP's vpRobot::saturateVelocities): when some |u_i| exceeds
// limits_i, scales the whole command by min_i limits_i / |u_i|, so its direction is kept. Returns
// the scale applied (1 when within limits). The one saturation of a command: the control law's,
// the simulated robot's (World) and so robot-sim's (docs/protocol.md section 3, rule 4).
double saturateCommand(Command& u, const Eigen::Vector4d& limits);

// bMc: camera pose in the base frame, (2.16)-(2.18) with theta_B = 0.
Pose cameraInBase(const RobotModel& m, const ArmState& arm);
// wMb: base pose in the world (rotation about y by the heading).
Pose baseInWorld(const BasePose& base);
// wMc = wMb * bMc.
Pose cameraInWorld(const RobotModel& m, const BasePose& base, const ArmState& arm);

// The arm angles that put the camera centre at height y in {B} (y down) with the given tilt
// (theta1 + theta2), from (2.17); nullopt when out of reach or beyond the joint bounds.
std::optional<ArmState> armForCamera(const RobotModel& m, double y, double tilt);

// bJr (6x4), (2.25): u -> [linear velocity of the camera origin; angular velocity of {C}], both
// expressed in {B}.
Matrix64 robotJacobian(const RobotModel& m, const ArmState& arm);

// Image Jacobian (2.10) of one point, pixel coordinates (u, v) measured from the principal point,
// depth z, acting on the camera twist [T; w] expressed in {C}.
Eigen::Matrix<double, 2, 6> pointJacobian(double u, double v, double z, const CameraModel& cam);
// cJi (4x6), (2.11): two points stacked, f = [u1 v1 u2 v2] from the principal point.
Matrix46 imageJacobian(const Eigen::Vector4d& f, const Eigen::Vector2d& depths,
                       const CameraModel& cam);

enum class JacobianModel {
  Exact,   // cVb = blockdiag(bRc^T, bRc^T): the correction in docs/control.md (default)
  Thesis,  // cVb = bMc^-1 with bMc = [[R, sk(r) R], [0, R]] as printed in (2.27)
};

// The thesis's (2.27) velocity transform as printed: bV = M cV.
Matrix6d thesisTwistMatrix(const Pose& bMc);
// Maps a {B} twist [T; w] (as from bJr) to the {C} twist the image Jacobian expects.
Matrix6d twistBaseToCamera(const Pose& bMc, JacobianModel model);

// J = cJi * cVb * bJr (4x4): f_dot = J u, f in pixels from the principal point (2.30).
struct FeatureJacobian {
  Eigen::Matrix4d J;
  Matrix46 J_image;
  Matrix64 J_robot;
};
FeatureJacobian featureJacobian(const RobotModel& m, const CameraModel& cam, const ArmState& arm,
                                const Eigen::Vector4d& f_centered, const Eigen::Vector2d& depths,
                                JacobianModel model = JacobianModel::Exact);

// Projects a point given in {C} to pixel coordinates from the principal point.
Eigen::Vector2d projectCentered(const Eigen::Vector3d& p_c, const CameraModel& cam);

// Image features (origin at the top-left pixel) <-> coordinates from the principal point.
Eigen::Vector4d centerFeatures(const Eigen::Vector4d& f_image, const CameraModel& cam);
Eigen::Vector4d uncenterFeatures(const Eigen::Vector4d& f_centered, const CameraModel& cam);

}  // namespace visgrasp
