// The feature Jacobian against central finite differences of forward kinematics + projection.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "control/kinematics.h"

namespace visgrasp {
namespace {

// Robot configuration q = (base x, base z, heading, theta1, theta2).
struct State {
  BasePose base;
  ArmState arm;
};

// Integrates q along u for time t, exactly (unicycle arc): q_dot = (v sin h, v cos h, w, dth1, dth2).
State move(const State& s, const Command& u, double t) {
  State n = s;
  const double v = u[0], w = u[1], h = s.base.heading;
  if (std::abs(w) < 1e-12) {
    n.base.x += v * t * std::sin(h);
    n.base.z += v * t * std::cos(h);
  } else {
    n.base.x += v / w * (std::cos(h) - std::cos(h + w * t));
    n.base.z += v / w * (std::sin(h + w * t) - std::sin(h));
  }
  n.base.heading += w * t;
  n.arm.theta1 += u[2] * t;
  n.arm.theta2 += u[3] * t;
  return n;
}

// Features (from the principal point) of two world points seen from state s.
Eigen::Vector4d features(const RobotModel& m, const CameraModel& cam, const State& s,
                         const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Pose cMw = cameraInWorld(m, s.base, s.arm).inverse();
  Eigen::Vector4d f;
  f.head<2>() = projectCentered(cMw * p1, cam);
  f.tail<2>() = projectCentered(cMw * p2, cam);
  return f;
}

struct Fixture {
  RobotModel m;
  CameraModel cam;
  State s;
  Eigen::Vector3d p1, p2;  // world points
  Eigen::Vector4d f;       // their features
  Eigen::Vector2d z;       // their depths
};

Fixture randomFixture(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * U(rng); };
  Fixture fx;
  fx.m.L1 = in(0.15, 0.5);
  fx.m.L2 = in(0.1, 0.4);
  fx.m.L3 = in(0.0, 0.12);
  fx.m.theta_x = in(-0.08, 0.08);
  fx.cam.lx = in(300, 900);
  fx.cam.ly = fx.cam.lx * in(0.95, 1.05);
  fx.s.base = {in(-2, 2), in(-2, 2), in(-3, 3)};
  fx.s.arm = {in(-0.5, 0.5), in(-1.2, 1.2)};
  const Pose wMc = cameraInWorld(fx.m, fx.s.base, fx.s.arm);
  Eigen::Vector3d pc[2];
  for (int i = 0; i < 2; ++i) {
    const double z = in(0.2, 3.0);
    const double u = in(-300, 300), v = in(-220, 220);
    pc[i] = {u * z / fx.cam.lx, v * z / fx.cam.ly, z};
    fx.z[i] = z;
  }
  fx.p1 = wMc * pc[0];
  fx.p2 = wMc * pc[1];
  fx.f = features(fx.m, fx.cam, fx.s, fx.p1, fx.p2);
  return fx;
}

Eigen::Matrix4d finiteDifferenceJacobian(const Fixture& fx, double eps = 1e-6) {
  Eigen::Matrix4d J;
  for (int j = 0; j < 4; ++j) {
    const Command e = Command::Unit(j);
    J.col(j) = (features(fx.m, fx.cam, move(fx.s, e, eps), fx.p1, fx.p2) -
                features(fx.m, fx.cam, move(fx.s, e, -eps), fx.p1, fx.p2)) /
               (2 * eps);
  }
  return J;
}

TEST(FeatureJacobian, MatchesFiniteDifferencesOver500RandomStates) {
  std::mt19937 rng(2);
  double worst = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Fixture fx = randomFixture(rng);
    const Eigen::Matrix4d fd = finiteDifferenceJacobian(fx);
    const Eigen::Matrix4d J = featureJacobian(fx.m, fx.cam, fx.s.arm, fx.f, fx.z).J;
    const double rel = (J - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
    worst = std::max(worst, rel);
    ASSERT_LT(rel, 1e-5) << "trial " << trial << "\nJ=\n" << J << "\nfd=\n" << fd;
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(RobotJacobian, MatchesFiniteDifferencesOfTheCameraPose) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Fixture fx = randomFixture(rng);
    // bJr gives the camera's linear and angular velocity in {B} when the base frame sits at the
    // current base pose: compare with differences of wMc expressed in the current {B}.
    const Pose wMb = baseInWorld(fx.s.base);
    const Matrix64 J = robotJacobian(fx.m, fx.s.arm);
    const double eps = 1e-6;
    for (int j = 0; j < 4; ++j) {
      const Command e = Command::Unit(j);
      const Pose a = wMb.inverse() * cameraInWorld(fx.m, move(fx.s, e, eps).base, move(fx.s, e, eps).arm);
      const Pose b = wMb.inverse() * cameraInWorld(fx.m, move(fx.s, e, -eps).base, move(fx.s, e, -eps).arm);
      const Eigen::Vector3d lin = (a.t - b.t) / (2 * eps);
      const Eigen::Matrix3d dR = (a.R - b.R) / (2 * eps);
      const Eigen::Matrix3d W = dR * cameraInBase(fx.m, fx.s.arm).R.transpose();  // skew(omega)
      const Eigen::Vector3d ang(W(2, 1), W(0, 2), W(1, 0));
      EXPECT_LT((lin - J.col(j).head<3>()).norm(), 1e-7) << "column " << j;
      EXPECT_LT((ang - J.col(j).tail<3>()).norm(), 1e-7) << "column " << j;
    }
  }
}

TEST(ImageJacobian, MatchesFiniteDifferencesOfTheProjection) {
  CameraModel cam;
  const Eigen::Vector3d p(0.12, -0.07, 0.9);
  const Eigen::Vector2d f = projectCentered(p, cam);
  const auto L = pointJacobian(f.x(), f.y(), p.z(), cam);
  const double eps = 1e-6;
  for (int j = 0; j < 6; ++j) {
    // Camera moving with twist e: a fixed point moves as p_dot = -T - w x p in {C}.
    Vector6d e = Vector6d::Unit(j);
    auto moved = [&](double t) {
      const Eigen::Vector3d T = e.head<3>() * t, w = e.tail<3>() * t;
      const Eigen::Matrix3d R = Eigen::AngleAxisd(w.norm(), w.norm() > 0 ? w.normalized() : Eigen::Vector3d::UnitX()).toRotationMatrix();
      return projectCentered(R.transpose() * (p - T), cam);
    };
    const Eigen::Vector2d fd = (moved(eps) - moved(-eps)) / (2 * eps);
    EXPECT_LT((fd - L.col(j)).norm(), 1e-4 * (1 + L.col(j).norm())) << "column " << j;
  }
}

TEST(ThesisModel, ReproducesEquation227AsPrinted) {
  std::mt19937 rng(4);
  const Fixture fx = randomFixture(rng);
  const Pose bMc = cameraInBase(fx.m, fx.s.arm);
  const Matrix6d M = thesisTwistMatrix(bMc);
  // (2.27): bT = R cT + r x (R cW), bW = R cW.
  const Eigen::Vector3d cT(0.3, -0.2, 0.5), cW(0.1, 0.4, -0.3);
  Vector6d cV;
  cV << cT, cW;
  const Vector6d bV = M * cV;
  EXPECT_LT((bV.head<3>() - (bMc.R * cT + bMc.t.cross(bMc.R * cW))).norm(), 1e-12);
  EXPECT_LT((bV.tail<3>() - bMc.R * cW).norm(), 1e-12);
  // The thesis model uses its inverse (2.30).
  EXPECT_LT((twistBaseToCamera(bMc, JacobianModel::Thesis) * M - Matrix6d::Identity()).norm(), 1e-12);
  const auto thesis = featureJacobian(fx.m, fx.cam, fx.s.arm, fx.f, fx.z, JacobianModel::Thesis);
  EXPECT_LT((thesis.J - thesis.J_image * M.inverse() * thesis.J_robot).norm(), 1e-8);
}

TEST(ThesisModel, DiffersFromFiniteDifferencesWhereTheExactModelAgrees) {
  // The lever arm counted twice: the thesis's J is visibly wrong (docs/control.md, twist transform).
  Fixture fx;
  fx.m.L1 = 0.30;
  fx.m.L2 = 0.25;
  fx.m.L3 = 0.06;
  fx.cam.lx = fx.cam.ly = 580;
  fx.s.arm = {0.2, -0.3};
  const Pose wMc = cameraInWorld(fx.m, fx.s.base, fx.s.arm);
  fx.p1 = wMc * Eigen::Vector3d(-0.04, -0.05, 1.0);
  fx.p2 = wMc * Eigen::Vector3d(0.03, 0.05, 1.0);
  fx.z = {1.0, 1.0};
  fx.f = features(fx.m, fx.cam, fx.s, fx.p1, fx.p2);
  const Eigen::Matrix4d fd = finiteDifferenceJacobian(fx);
  const double exact = (featureJacobian(fx.m, fx.cam, fx.s.arm, fx.f, fx.z).J - fd).cwiseAbs().maxCoeff();
  const double thesis =
      (featureJacobian(fx.m, fx.cam, fx.s.arm, fx.f, fx.z, JacobianModel::Thesis).J - fd).cwiseAbs().maxCoeff();
  EXPECT_LT(exact, 1e-4);
  EXPECT_GT(thesis, 100.0);  // px/s per unit command
}

TEST(ForwardKinematics, AtZeroAnglesTheCameraLooksForwardAtTheArmTip) {
  RobotModel m;
  const Pose p = cameraInBase(m, {});
  EXPECT_LT((p.t - Eigen::Vector3d(0, m.L3, m.L1 + m.L2)).norm(), 1e-12);
  EXPECT_LT((p.R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  // Positive tilt raises the optical axis (y points down).
  const Pose up = cameraInBase(m, {0.1, 0.2});
  EXPECT_LT(up.R.col(2).y(), 0.0);
}

// A camera mounting pitch (the simulated world's world.mount_pitch) turns the optical axis up by
// that angle on top of the arm's tilt and moves the camera centre nowhere.
TEST(Kinematics, MountingPitchTiltsOnlyTheCamera) {
  RobotModel m;
  const ArmState arm{0.2, -0.35};
  RobotModel pitched = m;
  pitched.mount_pitch = 0.05;
  const Pose a = cameraInBase(m, arm), b = cameraInBase(pitched, arm);
  EXPECT_LT((a.t - b.t).norm(), 1e-15);
  auto elevation = [](const Pose& p) {  // of the optical axis, positive up (y down)
    const Eigen::Vector3d z = p.R.col(2);
    return std::atan2(-z.y(), z.z());
  };
  EXPECT_NEAR(elevation(a), arm.tilt(), 1e-12);
  EXPECT_NEAR(elevation(b), arm.tilt() + 0.05, 1e-12);
  EXPECT_NEAR((b.R.transpose() * b.R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace visgrasp
