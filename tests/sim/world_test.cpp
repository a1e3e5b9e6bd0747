// The simulated world: exact base motion, limits, joint lag, encoders, gripper, target motion.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/world.h"

namespace visgrasp {
namespace {

WorldConfig config() {
  WorldConfig c;
  c.target_start = placeOnSupport(c.target, 0.0, 1.0, c.robot.shoulder_height);
  return c;
}

TEST(Unicycle, ArcMatchesTheClosedFormCircle) {
  // Constant v and w: a circle of radius v/w about the centre left of the start heading.
  const double v = 0.2, w = 0.5;
  BasePose p{0.3, -0.2, 0.4};
  const Eigen::Vector2d centre(p.x + v / w * std::cos(p.heading),
                               p.z - v / w * std::sin(p.heading));
  BasePose q = p;
  for (int i = 0; i < 1000; ++i) q = integrateUnicycle(q, v, w, 0.0123);
  const double t = 1000 * 0.0123;
  EXPECT_NEAR(q.heading, p.heading + w * t, 1e-12);
  EXPECT_NEAR(std::hypot(q.x - centre.x(), q.z - centre.y()), v / w, 1e-12);
  // Closed form: position on the circle at angle heading.
  EXPECT_NEAR(q.x, centre.x() - v / w * std::cos(q.heading), 1e-11);
  EXPECT_NEAR(q.z, centre.y() + v / w * std::sin(q.heading), 1e-11);
  // One big step equals many small ones (exact, not Euler).
  const BasePose big = integrateUnicycle(p, v, w, t);
  EXPECT_NEAR(big.x, q.x, 1e-11);
  EXPECT_NEAR(big.z, q.z, 1e-11);
}

TEST(Unicycle, StraightLineAndTinyTurns) {
  const BasePose p{0, 0, 0.3};
  const BasePose a = integrateUnicycle(p, 0.5, 0.0, 2.0);
  EXPECT_NEAR(a.x, std::sin(0.3), 1e-15);
  EXPECT_NEAR(a.z, std::cos(0.3), 1e-15);
  const BasePose b = integrateUnicycle(p, 0.5, 1e-12, 2.0);
  EXPECT_NEAR(b.x, a.x, 1e-12);
  EXPECT_NEAR(b.z, a.z, 1e-12);
}

TEST(World, BaseRespectsSpeedAndAccelerationLimits) {
  World w(config());
  const RobotModel& m = w.config().robot;
  w.command(Command(10.0, -10.0, 0, 0));
  const double dt = 0.01;
  double v_prev = 0, w_prev = 0;
  for (int i = 0; i < 300; ++i) {
    w.step(dt);
    EXPECT_LE(w.truth().v - v_prev, m.v_accel_max * dt + 1e-12);
    EXPECT_LE(w_prev - w.truth().w, m.w_accel_max * dt + 1e-12);
    v_prev = w.truth().v;
    w_prev = w.truth().w;
  }
  // Saturated by the worst ratio (v: 10 / v_max): w keeps its share of the command.
  EXPECT_NEAR(w.truth().v, m.v_max, 1e-12);
  EXPECT_NEAR(w.truth().w, -m.v_max, 1e-12);
}

// A command beyond the limits is scaled as a whole by its worst ratio, so the robot moves in the
// commanded direction (a curve of the commanded radius, joints in the commanded proportion);
// clipping each axis on its own would drive another curve.
TEST(World, ACommandBeyondTheLimitsKeepsItsDirection) {
  WorldConfig c = config();
  c.robot.v_accel_max = c.robot.w_accel_max = 1e9;  // speeds reached within one step
  c.robot.joint_accel_max = 1e9;
  c.robot.joint_time_constant = 0;
  World w(c);
  const Command u(1.2, 0.5, -0.4, 0.3);  // v is 4x its limit, w half of its own
  w.command(u);
  w.step(0.01);
  const Command got(w.truth().v, w.truth().w, w.truth().dtheta1, w.truth().dtheta2);
  const double scale = c.robot.v_max / u[0];
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], u[i] * scale, 1e-12) << "axis " << i;
  EXPECT_NEAR(got[0], c.robot.v_max, 1e-12);
  EXPECT_NEAR(got[0] / got[1], u[0] / u[1], 1e-9);  // the radius of the commanded curve
}

TEST(World, JointsFollowAFirstOrderLagWithinTheirSpeedLimit) {
  WorldConfig c = config();
  c.robot.joint_time_constant = 0.1;
  c.robot.joint_accel_max = 1e9;  // the lag alone
  World w(c);
  // theta2 asks 5x its limit: the whole command is scaled by 1/5 (direction kept).
  w.command(Command(0, 0, 0.2, -5.0 * c.robot.dtheta2_max));
  w.step(0.1);  // one time constant
  EXPECT_NEAR(w.truth().dtheta1, 0.04 * (1 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(w.truth().dtheta2, -c.robot.dtheta2_max * (1 - std::exp(-1.0)), 1e-12);
  // Angle is the exact integral of the lagged rate: cmd * (t - tau (1 - e^{-t/tau})).
  EXPECT_NEAR(w.truth().arm.theta1, 0.04 * (0.1 - 0.1 * (1 - std::exp(-1.0))), 1e-12);
}

// robot.joint_accel_max: a joint's rate rises at that acceleration, its angle as 1/2 a t^2, until
// the lag's own (slower) approach takes over; then it holds the commanded rate.
TEST(World, JointsAccelerateAtMostAtTheirLimit) {
  WorldConfig c = config();
  c.robot.joint_time_constant = 0;  // the servo would follow at once
  c.robot.joint_accel_max = 2.0;
  World w(c);
  w.command(Command(0, 0, 0.5, -0.5));
  for (int i = 0; i < 24; ++i) {
    w.step(0.01);
    const double t = 0.01 * (i + 1);
    ASSERT_NEAR(w.truth().dtheta1, 2.0 * t, 1e-12) << t;
    ASSERT_NEAR(w.truth().dtheta2, -2.0 * t, 1e-12) << t;
    ASSERT_NEAR(w.truth().arm.theta1, 0.5 * 2.0 * t * t, 1e-12) << t;
  }
  w.step(0.01);
  EXPECT_NEAR(w.truth().dtheta1, 0.5, 1e-12);  // reached after 0.25 s, then held
  const double at = w.truth().arm.theta1;
  w.step(0.01);
  EXPECT_NEAR(w.truth().dtheta1, 0.5, 1e-12);
  EXPECT_NEAR(w.truth().arm.theta1 - at, 0.5 * 0.01, 1e-12);
}

// The world is not the model (issue 16): counts of the true wheels and encoders read with the
// profile's radius, track and counts per revolution report a scaled motion.
TEST(World, CountsReadWithTheModelScaleTheReportedMotion) {
  WorldConfig c = config();
  c.robot.v_accel_max = 1e9;
  RobotModel model = c.robot;
  c.robot.wheel_radius = model.wheel_radius * 1.04;       // true wheels 4 % larger
  c.robot.joint_encoder_cpr = 4505;                      // true encoders, the model says 4096
  c.reading = model;
  World w(c);
  w.command(Command(0.2, 0, 0.3, 0));
  for (int i = 0; i < 100; ++i) w.step(0.01);
  // Odometry: the wheels turn as the true radius says, read with the model's.
  EXPECT_NEAR(w.sensors().odometry.z / w.truth().base.z, 1 / 1.04, 2e-3);
  EXPECT_NEAR(w.sensors().arm.theta1 / w.truth().arm.theta1, 4505.0 / 4096.0, 2e-3);
  EXPECT_EQ(jointReading(c.robot, model, w.truth().arm).theta1, w.sensors().arm.theta1);
}

TEST(World, EncodersQuantiseAndOdometryFollowsTheWheels) {
  WorldConfig c = config();
  c.robot.joint_encoder_cpr = 1000;
  World w(c);
  w.command(Command(0.2, 0.3, 0.1, 0));
  for (int i = 0; i < 300; ++i) w.step(1.0 / 30);
  const double q = 2 * std::numbers::pi / 1000;
  EXPECT_NEAR(w.sensors().arm.theta1, w.truth().arm.theta1, q / 2 + 1e-12);
  EXPECT_EQ(std::fmod(std::abs(w.sensors().arm.theta1) + 1e-12, q) < 2e-12, true);
  // Odometry from 4096-count wheel encoders stays within a millimetre over 10 s of driving.
  EXPECT_NEAR(w.sensors().odometry.x, w.truth().base.x, 2e-3);
  EXPECT_NEAR(w.sensors().odometry.z, w.truth().base.z, 2e-3);
  EXPECT_NEAR(w.sensors().odometry.heading, w.truth().base.heading, 5e-3);
}

TEST(World, GripperTakesItsTimeAndCatchesACanBetweenTheJaws) {
  WorldConfig c = config();
  World probe(c);
  // Put the can's axis exactly at the jaw centre.
  const Eigen::Vector3d jaw = probe.jawCenter();
  c.target_start = placeOnSupport(c.target, jaw.x(), jaw.z(), c.robot.shoulder_height);
  c.target_start.center_w.y() = jaw.y();
  World w(c);
  w.gripper(true);
  const int steps = int(std::lround(c.robot.gripper_time / 0.01));
  for (int i = 0; i < steps - 1; ++i) {
    w.step(0.01);
    ASSERT_EQ(w.sensors().gripper, GripperState::Closing) << i;
  }
  w.step(0.01);
  EXPECT_EQ(w.sensors().gripper, GripperState::Holding);
  // The held can moves with the robot.
  const Eigen::Vector3d before = w.target().center_w;
  w.command(Command(0.2, 0, 0, 0));
  for (int i = 0; i < 50; ++i) w.step(0.02);
  EXPECT_GT(w.target().center_w.z() - before.z(), 0.1);
}

TEST(World, GripperClosesEmptyWhenTheCanIsOutOfReach) {
  World w(config());  // can 1 m ahead, jaws 0.65 m ahead
  w.gripper(true);
  for (int i = 0; i < 100; ++i) w.step(0.01);
  EXPECT_EQ(w.sensors().gripper, GripperState::Closed);
  w.gripper(false);
  w.step(0.01);
  EXPECT_EQ(w.sensors().gripper, GripperState::Opening);
}

TEST(World, TargetFollowsItsVelocityAndPath) {
  WorldConfig c = config();
  c.motion.kind = TargetMotion::Kind::Velocity;
  c.motion.velocity = {0.03, -0.01};
  c.motion.start_time = 1.0;
  World w(c);
  EXPECT_NEAR(w.targetAt(0.5).center_w.x(), c.target_start.center_w.x(), 1e-12);
  EXPECT_NEAR(w.targetAt(3.0).center_w.x(), c.target_start.center_w.x() + 0.06, 1e-12);
  EXPECT_NEAR(w.targetAt(3.0).center_w.z(), c.target_start.center_w.z() - 0.02, 1e-12);
  c.motion = {};
  c.motion.kind = TargetMotion::Kind::Path;
  c.motion.path = {{0.5, 1.0}, {0.5, 2.0}};
  c.motion.speed = 0.1;
  World p(c);
  EXPECT_NEAR(p.targetAt(5.0).center_w.x(), 0.5, 1e-12);  // end of the first leg
  EXPECT_NEAR(p.targetAt(10.0).center_w.z(), 1.5, 1e-12);
  EXPECT_NEAR(p.targetAt(100.0).center_w.z(), 2.0, 1e-12);  // stays at the end
}

TEST(World, NonFiniteCommandsStopTheRobot) {
  World w(config());
  w.command(Command(0.2, 0, 0, 0));
  w.step(0.5);
  w.command(Command(NAN, 0, 0, 0));
  EXPECT_EQ(w.commanded(), Command::Zero());
}

}  // namespace
}  // namespace visgrasp
