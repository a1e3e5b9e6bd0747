// Behaviour arbitration: which layer acts, the far/near hysteresis, loss and prediction, the
// grasp sequence, safety; and a whole grasp in the simulator.
#include <gtest/gtest.h>

#include "behavior/arbiter.h"
#include "sim/sim_run.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

struct ArbiterFixture : ::testing::Test {
  RobotModel robot;
  CameraModel camera;
  BehaviorConfig config;
  DesiredFeatures desired;
  double time = 0, dt = 1.0 / 30;

  ArbiterFixture() {
    desired.far = {290, 180, 350, 300};
    desired.near = {200, 150, 440, 330};
  }
  Arbiter make() {
    Arbiter a(robot, camera, config);
    a.setDesired(desired);
    return a;
  }
  static Perception far(double shift = 20) {
    Perception p;
    p.far_found = true;
    p.far = {300 + shift, 200, 340 + shift, 280};
    p.far_depths = {1.0, 1.0};
    return p;
  }
  static Perception near(Perception p, double shift = 20) {
    p.near_found = true;
    p.near = {210 + shift, 160, 430 + shift, 320};
    p.near_depths = {0.2, 0.2};
    return p;
  }
  // Far features, and near features exactly at their goal (what starts Grasp).
  Perception atNearGoal() const {
    Perception p = far();
    p.near_found = true;
    p.near = desired.near;
    p.near_depths = {0.15, 0.15};
    return p;
  }
  Decision step(Arbiter& a, const Perception& p, RobotFeedback fb = {}, SafetyInputs s = {}) {
    const Decision d = a.tick(p, fb, s, time, dt);
    time += dt;
    return d;
  }
};

TEST_F(ArbiterFixture, FarFeaturesDriveApproachFar) {
  Arbiter a = make();
  const Decision d = step(a, far());
  EXPECT_EQ(d.behavior, Behavior::ApproachFar);
  EXPECT_GT(d.u.norm(), 0.0);
  const auto events = a.takeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].text().find("approach_far"), std::string::npos);
}

TEST_F(ArbiterFixture, NearSuppressesFarOnlyAfterEnoughFramesAndFallsBackWithHysteresis) {
  config.near_enter_frames = 3;
  config.near_exit_frames = 5;
  Arbiter a = make();
  EXPECT_EQ(step(a, near(far())).behavior, Behavior::ApproachFar);
  EXPECT_EQ(step(a, near(far())).behavior, Behavior::ApproachFar);
  EXPECT_EQ(step(a, near(far())).behavior, Behavior::ApproachNear);
  // A flickering near detection does not chatter back to far...
  for (int i = 0; i < 4; ++i) EXPECT_EQ(step(a, far()).behavior, Behavior::ApproachNear) << i;
  EXPECT_EQ(step(a, near(far())).behavior, Behavior::ApproachNear);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(step(a, far()).behavior, Behavior::ApproachNear) << i;
  // ...but five misses in a row with far features in view do.
  EXPECT_EQ(step(a, far()).behavior, Behavior::ApproachFar);
  const auto events = a.takeEvents();
  EXPECT_EQ(events.back().text(), "approach_near -> approach_far: near features lost");
}

TEST_F(ArbiterFixture, LostFeaturesArePredictedForTheHoldTimeThenTheRobotStops) {
  config.lost_hold = 0.3;
  Arbiter a = make();
  step(a, far());
  Perception none;
  int predicted = 0;
  Decision d;
  for (int i = 0; i < 30; ++i) {
    d = step(a, none);
    if (d.predicted) {
      ++predicted;
      EXPECT_EQ(d.behavior, Behavior::ApproachFar);
      EXPECT_TRUE(d.features.allFinite());
    }
  }
  EXPECT_EQ(predicted, int(config.lost_hold / dt));  // 9 frames of prediction
  EXPECT_EQ(d.behavior, Behavior::Idle);
  EXPECT_EQ(d.u, Command::Zero());
}

TEST_F(ArbiterFixture, SearchTurnsTowardsWhereTheTargetWasLastSeen) {
  config.search = true;
  config.lost_hold = 0.0;
  Arbiter a = make();
  step(a, far(200));  // target on the right of the image
  Decision d;
  for (int i = 0; i < 3; ++i) d = step(a, Perception{});
  EXPECT_EQ(d.behavior, Behavior::Search);
  EXPECT_GT(d.u[1], 0.0);  // positive w turns towards +x (right)
  EXPECT_EQ(d.u[0], 0.0);
}

TEST_F(ArbiterFixture, SafetyOverridesEverything) {
  Arbiter a = make();
  step(a, far());
  SafetyInputs estop;
  estop.estop = true;
  Decision d = step(a, far(), {}, estop);
  EXPECT_EQ(d.behavior, Behavior::Safety);
  EXPECT_EQ(d.u, Command::Zero());
  RobotFeedback lost;
  lost.link_ok = false;
  EXPECT_EQ(step(a, far(), lost).u, Command::Zero());
  Perception stale = far();
  stale.frame_age = 1.0;
  EXPECT_EQ(step(a, stale).behavior, Behavior::Safety);
  RobotFeedback fault;
  fault.joint_fault = true;
  EXPECT_EQ(step(a, far(), fault).behavior, Behavior::Safety);
  // Back to work when it clears.
  EXPECT_EQ(step(a, far()).behavior, Behavior::ApproachFar);
}

TEST_F(ArbiterFixture, AvoidStopsOrTurnsAwayFromACloseObstacle) {
  config.avoid_distance = 0.3;
  Arbiter a = make();
  RobotFeedback fb;
  fb.ranges = {1.0, 0.2};
  Decision d = step(a, far(), fb);
  EXPECT_EQ(d.behavior, Behavior::Avoid);
  EXPECT_EQ(d.u, Command::Zero());
  config.avoid_turn = true;
  Arbiter b = make();
  d = step(b, far(), fb);
  EXPECT_GT(std::abs(d.u[1]), 0.0);
  EXPECT_EQ(d.u[0], 0.0);
}

TEST_F(ArbiterFixture, GraspDrivesTheSetDistanceClosesAndConfirms) {
  config.near_enter_frames = 1;
  config.grasp_distance = 0.05;
  Arbiter a = make();
  // Near features at their goal: Grasp starts.
  const Perception at_goal = atNearGoal();
  step(a, at_goal);
  Decision d = step(a, at_goal);
  EXPECT_EQ(d.behavior, Behavior::Grasp);
  RobotFeedback fb;
  // Driving: forward until the near features' depth says 5 cm (the odometry counts only while
  // they are not seen: here 1 cm of it after they were lost at 3 cm).
  auto closer = [&](double z) {
    Perception p = at_goal;
    p.near_depths -= Eigen::Vector2d::Constant(z);
    return p;
  };
  for (double z = 0; z < 0.035; z += 0.01) {
    fb.odometry.z = 2 * z;  // the odometry says otherwise: the features win
    d = step(a, closer(z), fb);
    EXPECT_GT(d.u[0], 0.0) << z;
    EXPECT_FALSE(d.close_gripper) << z;
  }
  Perception lost = closer(0.03);
  lost.near_found = false;
  fb.odometry.z = 0.06 + 0.01;  // 1 cm since the features last showed 3 cm
  d = step(a, lost, fb);
  EXPECT_FALSE(d.close_gripper);
  fb.odometry.z = 0.061;
  d = step(a, closer(0.051), fb);
  EXPECT_TRUE(d.close_gripper);
  fb.gripper = GripperState::Closing;
  EXPECT_EQ(step(a, at_goal, fb).outcome, Outcome::Running);
  fb.gripper = GripperState::Holding;
  d = step(a, at_goal, fb);
  EXPECT_EQ(d.outcome, Outcome::Grasped);
  EXPECT_EQ(d.u, Command::Zero());
  EXPECT_EQ(step(a, at_goal, fb).behavior, Behavior::Done);
}

TEST_F(ArbiterFixture, AGripperThatClosesEmptyIsAMiss) {
  config.near_enter_frames = 1;
  config.grasp_distance = 0.0;
  Arbiter a = make();
  const Perception at_goal = atNearGoal();
  step(a, at_goal);
  step(a, at_goal);
  RobotFeedback fb;
  fb.gripper = GripperState::Closed;
  step(a, at_goal, fb);
  EXPECT_EQ(step(a, at_goal, fb).outcome, Outcome::Missed);
}

TEST_F(ArbiterFixture, AnotherTargetIdIsIgnored) {
  config.target_id = 2;
  Arbiter a = make();
  Perception other = far();
  other.id = 1;
  EXPECT_EQ(step(a, other).behavior, Behavior::Idle);
  other.id = 2;
  EXPECT_EQ(step(a, other).behavior, Behavior::ApproachFar);
}

TEST_F(ArbiterFixture, ParametersChangeOnlyBetweenTicks) {
  Arbiter a = make();
  const Decision before = step(a, far());
  BehaviorConfig faster = config;
  faster.far.gains.k *= 0.5;
  a.setConfig(faster);
  const Decision after = a.tick(far(), {}, {}, time, dt);
  EXPECT_NEAR(after.control.u.norm(), 0.5 * before.control.u.norm(),
              0.05 * before.control.u.norm());
}

// With a known latency the law servos from where the features will be when its command acts:
// the measured ones moved on by the image Jacobian times what the commands sent within the
// latency still drive (each held until the next). The expectation is built here from the
// commands the arbiter returned and the Jacobian of an arbiter without latency.
TEST_F(ArbiterFixture, WithALatencyTheLawServosFromWhereTheFeaturesWillBe) {
  config.track_moving = false;
  config.latency = 0.2;
  Arbiter a = make();
  config.latency = 0;
  Arbiter b = make();
  std::vector<std::pair<double, Command>> sent;
  Decision da, db;
  for (int i = 0; i < 12; ++i) {
    da = a.tick(far(), {}, {}, time, dt);
    db = b.tick(far(), {}, {}, time, dt);
    if (i < 11) sent.emplace_back(time, da.u);
    time += dt;
  }
  const double now = time - dt;
  Command on_the_way = Command::Zero();
  for (size_t k = 0; k < sent.size(); ++k) {
    const double from = std::max(sent[k].first, now - 0.2);
    const double to = k + 1 < sent.size() ? sent[k + 1].first : now;
    if (to > from) on_the_way += sent[k].second * (to - from);
  }
  ASSERT_GT(on_the_way.norm(), 1e-3);  // the robot was commanded to move
  const Eigen::Vector4d expected = db.control.error - db.control.J * on_the_way;
  EXPECT_LT((da.control.error - expected).norm(), 1e-6 * expected.norm())
      << da.control.error.transpose() << " vs " << expected.transpose();
  // Without a latency the law sees the measured features.
  EXPECT_LT((db.control.error - (desired.far - far().far)).norm(), 1e-9);
}

std::string scenarioPath(const std::string& name) {
  return std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

TEST(GraspEndToEnd, TheThesisExperimentEndsInAGraspWithTheIdealCamera) {
  Scenario sc = loadScenario(scenarioPath("thesis-experiment"));
  sc.params.setFromText("sim.camera", "ideal", "test");
  const RunResult r = runScenario(sc);
  EXPECT_EQ(r.summary.outcome, "grasped");
  bool saw_near = false, saw_grasp = false;
  for (const auto& e : r.events) {
    saw_near |= e.text().find("-> approach_near") != std::string::npos;
    saw_grasp |= e.text().find("-> grasp") != std::string::npos;
  }
  EXPECT_TRUE(saw_near);
  EXPECT_TRUE(saw_grasp);
}

TEST(GraspEndToEnd, AMovingTargetIsTrackedAndGrasped) {
  Scenario sc = loadScenario(scenarioPath("moving-target"));
  sc.params.setFromText("sim.camera", "ideal", "test");
  EXPECT_EQ(runScenario(sc).summary.outcome, "grasped");
  // Without the moving-target feedforward the same run misses.
  sc.params.set("behavior.track_moving", 0.0);
  EXPECT_NE(runScenario(sc).summary.outcome, "grasped");
}

// Issue 16: at the thesis's 7.5 frames/s with 0.4 to 0.8 s from capture to the motors, a forward
// drive by odometry alone overshoots the can (the commands on their way keep driving after it
// stopped: 2 to 4 cm against a 2 cm capture radius). The grasp measures the latency from the
// drive's onset and counts what is still on its way, so it holds without being told the latency.
TEST(GraspEndToEnd, TheGraspHoldsAtTheThesisFrameRateWithItsLatency) {
  for (const double latency : {0.4, 0.8}) {
    Scenario sc = loadScenario(scenarioPath("demo"));
    sc.params.setFromText("sim.camera", "ideal", "test");
    sc.params.set("sim.frame_rate", 7.5);
    sc.params.set("world.latency", latency);
    finalizeScenario(sc);
    ASSERT_DOUBLE_EQ(sc.frame_rate, 7.5);
    const RunResult r = runScenario(sc);
    EXPECT_EQ(r.summary.outcome, "grasped") << latency;
    bool measured = false;
    for (const auto& e : r.events)
      if (e.message.args.size() == 1 && e.text().find("(the latency)") != std::string::npos) {
        EXPECT_NEAR(std::stod(e.message.args[0]), latency, 0.05) << e.text();
        measured = true;
      }
    EXPECT_TRUE(measured) << latency;
  }
}

}  // namespace
}  // namespace visgrasp
