// The simulator behind the closed loop (issue 16): a world that is not the model, commands that
// reach the motors late, frames that are lost.
#include <gtest/gtest.h>

#include "sim/sim_camera.h"
#include "sim/sim_run.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

std::string scenarioPath(const std::string& name) {
  return std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

WorldConfig quickBase() {
  WorldConfig c;
  c.robot.v_accel_max = 1e9;  // the speed is reached within a step
  c.target_start = placeOnSupport(c.target, 0.0, 1.0, c.robot.shoulder_height);
  return c;
}

TEST(WorldRobot, ACommandReachesTheMotorsAfterTheLatency) {
  WorldRobot robot(quickBase(), 0.1);
  robot.send(Command(0.2, 0, 0, 0), false, 1);
  robot.advance(0.05);
  EXPECT_EQ(robot.world().truth().v, 0.0);
  EXPECT_EQ(robot.world().truth().base.z, 0.0);
  robot.advance(0.1);  // t = 0.15: moving since t = 0.1, exactly
  EXPECT_NEAR(robot.world().truth().base.z, 0.2 * 0.05, 1e-12);
  // stop() acts at once and drops what is on its way.
  robot.send(Command(0.3, 0, 0, 0), false, 2);
  robot.stop();
  robot.advance(0.3);
  EXPECT_EQ(robot.world().truth().v, 0.0);
}

TEST(WorldRobot, WithoutLatencyACommandActsAtOnce) {
  WorldRobot robot(quickBase());
  robot.send(Command(0.2, 0, 0, 0), false, 1);
  robot.advance(0.05);
  EXPECT_NEAR(robot.world().truth().base.z, 0.2 * 0.05, 1e-12);
}

TEST(SimCamera, ItsShareOfFramesIsLostAndARunGoesOnWithout) {
  Scenario sc = loadScenario(scenarioPath("thesis-sim1"));
  sc.params.set("world.frame_drop", 0.2);
  finalizeScenario(sc);
  const World world(sc.world);
  const WorldPoses poses(world);
  TruthCamera camera(sc, poses);
  int dropped = 0;
  for (int i = 0; i < 4000; ++i) {
    Frame f;
    dropped += camera.next(f) == FrameProvider::Result::Dropped;
  }
  EXPECT_NEAR(dropped / 4000.0, 0.2, 0.02);
  const RunSummary s = runScenario(sc).summary;
  EXPECT_EQ(s.outcome, "reached");
  EXPECT_NEAR(double(s.frames_dropped) / double(s.frames_dropped + s.ticks), 0.2, 0.04);
}

// The desired features are taught in the true world: a focal length 10 % longer than the model's
// spreads them 1.1 x about the principal point, a principal point 12 px to the right moves them
// 12 px; the pinhole says so.
TEST(TrueWorld, DesiredFeaturesAreCapturedThroughTheTrueCamera) {
  const Scenario exact = loadScenario(scenarioPath("thesis-sim1"));
  Scenario sc = exact;
  sc.params.set("world.focal_error", 0.1);
  finalizeScenario(sc);
  const double cx = exact.params.get("camera.cx"), cy = exact.params.get("camera.cy");
  const Eigen::Vector4d c(cx, cy, cx, cy);
  EXPECT_LT(((sc.far.features - c) - 1.1 * (exact.far.features - c)).norm(), 1e-9);
  sc = exact;
  sc.params.set("world.principal_dx", 12.0);
  finalizeScenario(sc);
  EXPECT_LT((sc.far.features - exact.far.features - Eigen::Vector4d(12, 0, 12, 0)).norm(), 1e-9);
}

// A can 20 % wider than its spec: the depth from its width (the model's diameter) is 1/1.2 of
// what the exact can gives from the same pose, and about 1/1.2 of the true depth throughout the
// approach (the thesis's width model adds its own few per cent); the run still converges.
TEST(TrueWorld, ACanWiderThanItsSpecScalesTheDepthEstimate) {
  const Scenario exact = loadScenario(scenarioPath("thesis-sim1"));
  Scenario sc = exact;
  sc.params.set("world.target_diameter_error", 0.2);
  finalizeScenario(sc);
  const RunResult r = runScenario(sc);
  const TickRecord first = runScenario(exact).ticks.front();  // the same start pose
  ASSERT_TRUE(first.far_found && r.ticks.front().far_found);
  EXPECT_NEAR(r.ticks.front().depth_est[0] / first.depth_est[0], 1 / 1.2, 1e-3);
  int checked = 0;
  for (const TickRecord& t : r.ticks)
    if (t.far_found && std::isfinite(t.depth_est[0])) {
      const double truth = 0.5 * (t.depth_true[0] + t.depth_true[1]);
      ASSERT_NEAR(t.depth_est[0] / truth, 1 / 1.2, 0.03) << t.time;
      ++checked;
    }
  EXPECT_GT(checked, 100);
  EXPECT_EQ(r.summary.outcome, "reached");
}

// A lens the model does not know: the rendered frame bends as the true lens does, so the
// detector (told of no distortion) finds the corners where the lens puts the true ones.
TEST(TrueWorld, TheRenderedCameraSeesThroughTheTrueLens) {
  Scenario sc = loadScenario(scenarioPath("thesis-experiment"));
  sc.params.set("world.k1", -0.15);
  finalizeScenario(sc);
  const World world(sc.world);
  const WorldPoses poses(world);
  RenderedCamera camera(sc, poses);
  Frame f;
  ASSERT_EQ(camera.next(f), FrameProvider::Result::Frame);
  ASSERT_TRUE(f.truth && f.truth->far.allVisible());
  TargetFamily family;
  family.targets.push_back(sc.target);
  DetectorPerceiver detector(sc.params, family);
  const Perception seen = detector.perceive(f, WorldRobot(sc.world).feedback());
  ASSERT_TRUE(seen.far_found);
  const Eigen::Vector4d lensed = PixelReading(sc)(f.truth->far.tlbr());
  const Eigen::Vector4d pinhole = f.truth->far.tlbr();
  EXPECT_LT((seen.far - lensed).cwiseAbs().maxCoeff(), 0.5);
  EXPECT_GT((pinhole - lensed).cwiseAbs().maxCoeff(), 2.0);  // the lens matters here
}

}  // namespace
}  // namespace visgrasp
