// One engine tick without the rendering: detection on a rendered 640x480 frame, perception,
// behaviour arbitration with the IBVS law, the tick record. Median and 99th percentile.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "behavior/tick_core.h"
#include "sim/render.h"
#include "sim/scenario.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

struct TickFixture {
  Scenario sc = loadScenario(std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/thesis-experiment.yaml");
  CameraModel cam = CameraModel::fromParams(sc.params);
  std::vector<cv::Mat> frames;
  TickFixture() {
    World world(sc.world);
    Renderer renderer;
    const TargetPlacement& p = sc.world.target_start;
    RenderScene scene = makeRenderScene(sc.params, sc.world.target, p.center_w.x(), p.center_w.z(),
                                        p.yaw, sc.support_y);
    std::mt19937 rng(1);
    // Frames along an approach: drive towards the target for a few seconds.
    for (int i = 0; i < 16; ++i) {
      cv::Mat f;
      renderer.render(scene, cam, world.cameraPose(), RenderOptions::fromParams(sc.params), rng, f);
      frames.push_back(f);
      world.command(Command(0.2, 0.15, -0.02, 0.0));
      for (int k = 0; k < 6; ++k) world.step(1.0 / 30);
    }
  }
};

double p99(const std::vector<double>& v) {
  std::vector<double> s = v;
  std::sort(s.begin(), s.end());
  return s[std::min(s.size() - 1, size_t(0.99 * double(s.size())))];
}

void BM_EngineTick(benchmark::State& state) {
  static TickFixture fx;
  vision::DetectorConfig dc = vision::DetectorConfig::fromParams(fx.sc.params);
  vision::Detector detector(dc);
  Arbiter arbiter(fx.sc.world.robot, fx.cam, BehaviorConfig::fromParams(fx.sc.params));
  DesiredFeatures d;
  d.far = fx.sc.far.features;
  d.near = fx.sc.near.features;
  arbiter.setDesired(d);
  RobotFeedback fb;
  fb.arm = fx.sc.world.start_arm;
  size_t i = 0;
  double t = 0;
  for (auto _ : state) {
    const cv::Mat& frame = fx.frames[i++ % fx.frames.size()];
    const Perception seen = perceptionFromDetection(detector.detect(frame), "width", nullptr);
    const Decision dec = arbiter.tick(seen, fb, {}, t, 1.0 / 30);
    TickRecord r = makeTickRecord(t, long(i), seen, dec, fb, nullptr);
    benchmark::DoNotOptimize(r);
    arbiter.takeEvents();
    t += 1.0 / 30;
  }
}
BENCHMARK(BM_EngineTick)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(1)
    ->Repetitions(2000)
    ->ComputeStatistics("p99", p99)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace visgrasp

BENCHMARK_MAIN();
