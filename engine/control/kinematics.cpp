#include "control/kinematics.h"

#include <algorithm>
#include <cmath>

namespace visgrasp {

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}
}  // namespace

Pose cameraInBase(const RobotModel& m, const ArmState& arm) {
  const double s1 = std::sin(arm.theta1), c1 = std::cos(arm.theta1);
  const double s12 = std::sin(arm.theta1 + arm.theta2), c12 = std::cos(arm.theta1 + arm.theta2);
  const double sx = std::sin(m.theta_x), cx = std::cos(m.theta_x);
  const double reach = m.L3 * s12 + m.L2 * c12 + m.L1 * c1;  // horizontal distance (2.17)
  Pose p;
  p.t << 0.0, m.L3 * c12 - m.L2 * s12 - m.L1 * s1, reach;
  // (2.18) with theta_B = 0: R = Rx(theta1 + theta2) Ry(theta_x); a mounting pitch adds to the
  // link's pitch in the rotation only.
  const double sp = std::sin(arm.theta1 + arm.theta2 + m.mount_pitch);
  const double cp = std::cos(arm.theta1 + arm.theta2 + m.mount_pitch);
  p.R << cx, 0, sx,            //
      sp * sx, cp, -sp * cx,  //
      -cp * sx, sp, cp * cx;
  return p;
}

Pose baseInWorld(const BasePose& base) {
  const double s = std::sin(base.heading), c = std::cos(base.heading);
  Pose p;
  p.R << c, 0, s, 0, 1, 0, -s, 0, c;
  p.t << base.x, 0.0, base.z;
  return p;
}

Pose cameraInWorld(const RobotModel& m, const BasePose& base, const ArmState& arm) {
  return baseInWorld(base) * cameraInBase(m, arm);
}

std::optional<ArmState> armForCamera(const RobotModel& m, double y, double tilt) {
  // y = L3 c12 - L2 s12 - L1 s1 with theta1 + theta2 = tilt.
  const double s1 = (m.L3 * std::cos(tilt) - m.L2 * std::sin(tilt) - y) / m.L1;
  if (!(std::abs(s1) <= 1.0)) return std::nullopt;
  ArmState a{std::asin(s1), 0.0};
  a.theta2 = tilt - a.theta1;
  if (a.theta1 < m.theta1_min || a.theta1 > m.theta1_max || a.theta2 < m.theta2_min ||
      a.theta2 > m.theta2_max)
    return std::nullopt;
  return a;
}

Matrix64 robotJacobian(const RobotModel& m, const ArmState& arm) {
  const double s1 = std::sin(arm.theta1), c1 = std::cos(arm.theta1);
  const double s12 = std::sin(arm.theta1 + arm.theta2), c12 = std::cos(arm.theta1 + arm.theta2);
  const double a = m.L3 * s12 + m.L2 * c12 + m.L1 * c1;
  const double a2 = m.L3 * s12 + m.L2 * c12;
  const double b = m.L3 * c12 - m.L2 * s12 - m.L1 * s1;
  const double b2 = m.L3 * c12 - m.L2 * s12;
  Matrix64 J;
  // columns: v_B, w_B, dtheta1, dtheta2 (2.25)
  J << 0, a, 0, 0,    //
      0, 0, -a, -a2,  //
      1, 0, b, b2,    //
      0, 0, 1, 1,     //
      0, 1, 0, 0,     //
      0, 0, 0, 0;
  return J;
}

Eigen::Matrix<double, 2, 6> pointJacobian(double u, double v, double z, const CameraModel& cam) {
  const double lx = cam.lx, ly = cam.ly;
  Eigen::Matrix<double, 2, 6> L;
  L << -lx / z, 0, u / z, u * v / ly, -(lx * lx + u * u) / lx, (lx / ly) * v,  //
      0, -ly / z, v / z, (ly * ly + v * v) / ly, -u * v / lx, -(ly / lx) * u;
  return L;
}

Matrix46 imageJacobian(const Eigen::Vector4d& f, const Eigen::Vector2d& depths,
                       const CameraModel& cam) {
  Matrix46 J;
  J.topRows<2>() = pointJacobian(f[0], f[1], depths[0], cam);
  J.bottomRows<2>() = pointJacobian(f[2], f[3], depths[1], cam);
  return J;
}

Matrix6d thesisTwistMatrix(const Pose& bMc) {
  Matrix6d M = Matrix6d::Zero();
  M.topLeftCorner<3, 3>() = bMc.R;
  M.topRightCorner<3, 3>() = skew(bMc.t) * bMc.R;
  M.bottomRightCorner<3, 3>() = bMc.R;
  return M;
}

Matrix6d twistBaseToCamera(const Pose& bMc, JacobianModel model) {
  Matrix6d V = Matrix6d::Zero();
  const Eigen::Matrix3d Rt = bMc.R.transpose();
  V.topLeftCorner<3, 3>() = Rt;
  V.bottomRightCorner<3, 3>() = Rt;
  if (model == JacobianModel::Thesis) {
    // Closed-form inverse of [[R, sk(r) R], [0, R]]: [[R^T, -R^T sk(r)], [0, R^T]].
    V.topRightCorner<3, 3>() = -Rt * skew(bMc.t);
  }
  return V;
}

FeatureJacobian featureJacobian(const RobotModel& m, const CameraModel& cam, const ArmState& arm,
                                const Eigen::Vector4d& f_centered, const Eigen::Vector2d& depths,
                                JacobianModel model) {
  FeatureJacobian out;
  out.J_image = imageJacobian(f_centered, depths, cam);
  out.J_robot = robotJacobian(m, arm);
  out.J = out.J_image * twistBaseToCamera(cameraInBase(m, arm), model) * out.J_robot;
  return out;
}

Eigen::Vector2d projectCentered(const Eigen::Vector3d& p_c, const CameraModel& cam) {
  return {cam.lx * p_c.x() / p_c.z(), cam.ly * p_c.y() / p_c.z()};
}

Eigen::Vector4d centerFeatures(const Eigen::Vector4d& f, const CameraModel& cam) {
  return {f[0] - cam.cx, f[1] - cam.cy, f[2] - cam.cx, f[3] - cam.cy};
}

Eigen::Vector4d uncenterFeatures(const Eigen::Vector4d& f, const CameraModel& cam) {
  return {f[0] + cam.cx, f[1] + cam.cy, f[2] + cam.cx, f[3] + cam.cy};
}

Eigen::Vector4d speedLimits(const RobotModel& m) {
  return {m.v_max, m.w_max, m.dtheta1_max, m.dtheta2_max};
}

double saturateCommand(Command& u, const Eigen::Vector4d& limits) {
  double worst = 1.0;
  for (int i = 0; i < 4; ++i) worst = std::max(worst, std::abs(u[i]) / limits[i]);
  if (worst > 1.0) u /= worst;
  return 1.0 / worst;
}

}  // namespace visgrasp
