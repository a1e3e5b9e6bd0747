// Control laws: singular targets, saturation, joint bounds, invalid input, closed-loop convergence.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "control/control_law.h"

namespace visgrasp {
namespace {

struct LoopWorld {
  RobotModel m;
  CameraModel cam;
  BasePose base;
  ArmState arm;
  Eigen::Vector3d p1, p2;  // world points: top-left and bottom-right corners

  // Features (image pixels) and true depths seen from the current state.
  std::pair<Eigen::Vector4d, Eigen::Vector2d> look() const {
    const Pose cMw = cameraInWorld(m, base, arm).inverse();
    const Eigen::Vector3d a = cMw * p1, b = cMw * p2;
    Eigen::Vector4d f;
    f << projectCentered(a, cam), projectCentered(b, cam);
    return {uncenterFeatures(f, cam), Eigen::Vector2d(a.z(), b.z())};
  }
  void apply(const Command& u, double dt) {
    const double h = base.heading;
    base.x += u[0] * dt * std::sin(h + 0.5 * u[1] * dt);
    base.z += u[0] * dt * std::cos(h + 0.5 * u[1] * dt);
    base.heading += u[1] * dt;
    arm.theta1 += u[2] * dt;
    arm.theta2 += u[3] * dt;
  }
};

// A target centred on the optical axis at the goal pose: the two corners are symmetric about the
// principal point at equal depth, where J is exactly singular (docs/control.md, why the tilt row).
LoopWorld centredGoal(double distance) {
  LoopWorld w;
  w.arm = {0.1, -0.1};
  const Pose wMc = cameraInWorld(w.m, w.base, w.arm);
  w.p1 = wMc * Eigen::Vector3d(-0.035, -0.05, distance);
  w.p2 = wMc * Eigen::Vector3d(0.035, 0.05, distance);
  return w;
}

ControlInput inputAt(const LoopWorld& w, const Eigen::Vector4d& desired, double tilt_d) {
  const auto [f, z] = w.look();
  ControlInput in;
  in.features = f;
  in.desired = desired;
  in.depths = z;
  in.arm = w.arm;
  in.tilt_desired = tilt_d;
  return in;
}

double conditionOf(const Eigen::Matrix4d& J) {
  Eigen::JacobiSVD<Eigen::Matrix4d> svd(J);
  return svd.singularValues()(0) / svd.singularValues()(3);
}

class CentredTarget : public ::testing::TestWithParam<Law> {};

TEST_P(CentredTarget, GivesABoundedFiniteCommandAndTheRightStatus) {
  LoopWorld w = centredGoal(1.0);
  const auto [goal, z] = w.look();
  ASSERT_GT(conditionOf(featureJacobian(w.m, w.cam, w.arm, centerFeatures(goal, w.cam), z).J), 1e12);
  LawConfig cfg;
  cfg.law = GetParam();
  IbvsController c(w.m, w.cam, cfg);
  // Desired features a few pixels away, still at the singular pose.
  const ControlOutput o = c.step(inputAt(w, goal + Eigen::Vector4d(3, -2, 3, -2), w.arm.tilt()));
  ASSERT_TRUE(o.u.allFinite());
  EXPECT_LE(std::abs(o.u[0]), w.m.v_max + 1e-12);
  EXPECT_LE(std::abs(o.u[1]), w.m.w_max + 1e-12);
  EXPECT_LE(std::abs(o.u[2]), w.m.dtheta1_max + 1e-12);
  EXPECT_LE(std::abs(o.u[3]), w.m.dtheta2_max + 1e-12);
  switch (GetParam()) {
    case Law::Thesis:
      EXPECT_EQ(o.status, ControlStatus::StoppedAtSingularity);
      EXPECT_EQ(o.u, Command::Zero());
      break;
    case Law::Dls:
      EXPECT_EQ(o.status, ControlStatus::SlowingNearSingularity);
      EXPECT_GT(o.damping, 0.0);
      EXPECT_GT(o.u.norm(), 0.0);
      break;
    case Law::Augmented:
      EXPECT_TRUE(o.status == ControlStatus::Ok || o.status == ControlStatus::Saturated)
          << statusName(o.status);
      EXPECT_LT(o.cond, 100.0);  // the tilt row makes the problem well posed
      EXPECT_GT(o.u.norm(), 0.0);
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(AllLaws, CentredTarget,
                         ::testing::Values(Law::Thesis, Law::Dls, Law::Augmented),
                         [](const auto& info) { return std::string(lawName(info.param)); });

TEST(AugmentedLaw, ConvergesToACentredTargetOnTheKinematicsAlone) {
  LoopWorld w = centredGoal(0.6);
  const auto [goal, z] = w.look();
  const double tilt_d = w.arm.tilt();
  // Start further back, turned away and with the arm elsewhere.
  w.base = {0.05, -0.5, 0.1};
  w.arm = {-0.1, 0.15};
  LawConfig cfg;
  cfg.law = Law::Augmented;
  cfg.gains.k = Eigen::Vector4d::Constant(1.0);
  IbvsController c(w.m, w.cam, cfg);
  const double dt = 1.0 / 30;
  double err = 0;
  for (int i = 0; i < 30 * 20; ++i) {
    ControlInput in = inputAt(w, goal, tilt_d);
    in.time = i * dt;
    in.dt = dt;
    const ControlOutput o = c.step(in);
    ASSERT_NE(o.status, ControlStatus::InvalidInput);
    ASSERT_NE(o.status, ControlStatus::StoppedAtSingularity);
    w.apply(o.u, dt);
    err = o.error_norm1;
  }
  EXPECT_LT(err, 0.5);
  EXPECT_NEAR(w.arm.tilt(), tilt_d, 1e-3);
}

TEST(Saturation, ScalesAllAxesByTheWorstRatioKeepingDirection) {
  Command u(0.9, -0.5, 0.4, 3.0);
  const Command raw = u;
  const Eigen::Vector4d limits(0.3, 1.0, 0.8, 1.0);
  const double s = saturateCommand(u, limits);
  EXPECT_NEAR(s, 1.0 / 3.0, 1e-12);  // worst: v at 3x its limit, dtheta2 at 3x
  EXPECT_NEAR(u.normalized().dot(raw.normalized()), 1.0, 1e-12);
  EXPECT_NEAR((u.cwiseAbs().cwiseQuotient(limits)).maxCoeff(), 1.0, 1e-12);
  Command small(0.1, 0.1, 0.1, 0.1);
  EXPECT_EQ(saturateCommand(small, limits), 1.0);
  EXPECT_EQ(small, Command(0.1, 0.1, 0.1, 0.1));
}

TEST(JointBounds, AJointAtItsBoundIsNeverCommandedFurther) {
  RobotModel m;
  Command u(0, 0, 0.5, -0.5);
  ArmState at{m.theta1_max, m.theta2_min};
  EXPECT_TRUE(clipJointBounds(u, at, m, 1.0 / 30));
  EXPECT_EQ(u[2], 0.0);
  EXPECT_EQ(u[3], 0.0);
  // Away from the bound is allowed.
  Command back(0, 0, -0.5, 0.5);
  EXPECT_FALSE(clipJointBounds(back, at, m, 1.0 / 30));
  // Near the bound the rate is clipped to land on it.
  Command near(0, 0, 1.0, 0);
  ArmState close{m.theta1_max - 0.01, 0};
  EXPECT_TRUE(clipJointBounds(near, close, m, 0.1));
  EXPECT_NEAR(close.theta1 + near[2] * 0.1, m.theta1_max, 1e-12);
}

TEST(JointBounds, HoldInClosedLoopWhenTheGoalNeedsMore) {
  // A goal only reachable with theta1 beyond its bound: the loop must stop at the bound.
  LoopWorld w;
  w.arm = {0.9, -0.9};  // goal pose far outside the +-30 deg shoulder range
  const Pose wMc = cameraInWorld(w.m, w.base, w.arm);
  w.p1 = wMc * Eigen::Vector3d(-0.035, -0.05, 0.5);
  w.p2 = wMc * Eigen::Vector3d(0.045, 0.06, 0.5);
  const auto [goal, z] = w.look();
  w.arm = {0, 0};
  LawConfig cfg;
  IbvsController c(w.m, w.cam, cfg);
  bool hit = false;
  for (int i = 0; i < 300; ++i) {
    ControlInput in = inputAt(w, goal, 0.0);
    in.time = i / 30.0;
    const ControlOutput o = c.step(in);
    hit |= o.has(ControlStatus::JointAtBound);
    w.apply(o.u, in.dt);
    ASSERT_LE(w.arm.theta1, w.m.theta1_max + 1e-12);
    ASSERT_GE(w.arm.theta1, w.m.theta1_min - 1e-12);
  }
  EXPECT_TRUE(hit);
}

TEST(InvalidInput, NaNAnywhereStopsTheRobot) {
  LoopWorld w = centredGoal(1.0);
  const auto [goal, z] = w.look();
  LawConfig cfg;
  for (int field = 0; field < 5; ++field) {
    IbvsController c(w.m, w.cam, cfg);
    ControlInput in = inputAt(w, goal + Eigen::Vector4d::Constant(20), 0.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    switch (field) {
      case 0: in.features[1] = nan; break;
      case 1: in.desired[2] = std::numeric_limits<double>::infinity(); break;
      case 2: in.depths[0] = nan; break;
      case 3: in.depths[1] = -0.5; break;
      case 4: in.arm.theta2 = nan; break;
    }
    const ControlOutput o = c.step(in);
    EXPECT_EQ(o.status, ControlStatus::InvalidInput) << field;
    EXPECT_EQ(o.u, Command::Zero()) << field;
  }
}

TEST(ThesisLaw, SlowsDownInsideTheConditionBand) {
  LoopWorld w = centredGoal(1.0);
  w.p2 += Eigen::Vector3d(0.05, 0.0, 0.0);  // off centre: finite, large condition number
  const auto [f, z] = w.look();
  LawConfig cfg;
  cfg.law = Law::Thesis;
  const double cond = conditionOf(featureJacobian(w.m, w.cam, w.arm, centerFeatures(f, w.cam), z).J);
  cfg.cond_slow = cond / 2;
  cfg.cond_stop = cond * 2;
  IbvsController c(w.m, w.cam, cfg);
  const ControlOutput o = c.step(inputAt(w, f + Eigen::Vector4d(1, 1, 1, 1), 0));
  EXPECT_EQ(o.status, ControlStatus::SlowingNearSingularity);
  EXPECT_NEAR(o.slow_factor, (cfg.cond_stop - cond) / (cfg.cond_stop - cfg.cond_slow), 1e-9);
}

TEST(Gains, AdaptiveGainIsHighNearConvergenceAndOneFarAway) {
  GainConfig g;
  g.adaptive = true;
  g.adaptive_ratio = 4.0;
  g.adaptive_slope = 0.05;
  EXPECT_DOUBLE_EQ(g.factor(0.0), 4.0);
  EXPECT_NEAR(g.factor(1e6), 1.0, 1e-12);
  const double h = 1e-6;
  EXPECT_NEAR((g.factor(h) - g.factor(0)) / h, -0.05, 1e-6);  // slope at zero
  g.adaptive = false;
  EXPECT_EQ(g.factor(0.0), 1.0);
}

TEST(Gains, SmoothStartBeginsAtZeroAndReachesTheRawCommand) {
  LoopWorld w = centredGoal(1.0);
  w.p2 += Eigen::Vector3d(0.05, 0.0, 0.0);
  const auto [f, z] = w.look();
  LawConfig cfg;
  cfg.gains.k = Eigen::Vector4d::Constant(0.01);  // stay unsaturated
  IbvsController raw(w.m, w.cam, cfg);
  cfg.gains.smooth_start = 5.0;
  IbvsController smooth(w.m, w.cam, cfg);
  ControlInput in = inputAt(w, f + Eigen::Vector4d(10, 0, 10, 0), w.arm.tilt());
  in.time = 2.0;
  EXPECT_LT(smooth.step(in).u.norm(), 1e-15);
  in.time = 2.0 + 2.0;  // exp(-10): the raw command, within 5e-5 relative
  const Command r = raw.step(in).u, s = smooth.step(in).u;
  EXPECT_LT((r - s).norm(), 1e-4 * r.norm());
  smooth.reset();
  EXPECT_LT(smooth.step(in).u.norm(), 1e-15);  // restarts at zero
}

}  // namespace
}  // namespace visgrasp
