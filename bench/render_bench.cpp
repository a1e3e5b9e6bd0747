// Speed of the simulated camera's rendered mode: one 640x480 frame, single thread, medians.
#include <benchmark/benchmark.h>

#include "sim/render.h"

namespace visgrasp {
namespace {

// The default scene (parameters render.*): can on the floor `distance` ahead, seen from the
// robot's camera at the start pose with the arm level, looking slightly down.
struct Setup {
  ParamSet params;
  CameraModel cam;
  RenderScene scene;
  Pose wMc;
  explicit Setup(double distance, double support_y) : cam(CameraModel::fromParams(params)) {
    const RobotModel robot = RobotModel::fromParams(params);
    scene = makeRenderScene(params, defaultTargetSpec(), 0.05, distance, 0.3, support_y);
    wMc = cameraInWorld(robot, BasePose{0, 0, 0}, ArmState{-0.15, 0.0});
  }
};

void renderFrame(benchmark::State& state, double distance, double support_y, int blur) {
  Setup s(distance, support_y);
  RenderOptions opt = RenderOptions::fromParams(s.params);
  opt.blur_samples = blur;
  Pose open = s.wMc;
  open.t.z() -= 0.005;  // 5 mm of travel during the exposure
  Renderer renderer;
  std::mt19937 rng(1);
  cv::Mat img;
  for (auto _ : state) {
    renderer.render(s.scene, s.cam, s.wMc, opt, rng, img, blur > 1 ? &open : nullptr);
    benchmark::DoNotOptimize(img.data);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_RenderFar(benchmark::State& st) {
  renderFrame(st, 1.0, 0.45, 1);
}
void BM_RenderNear(benchmark::State& st) {
  renderFrame(st, 0.3, 0.45 - 0.33, 1);
}
void BM_RenderBlur4(benchmark::State& st) {
  renderFrame(st, 1.0, 0.45, 4);
}

BENCHMARK(BM_RenderFar)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_RenderNear)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_RenderBlur4)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();

void BM_GroundTruth(benchmark::State& state) {
  Setup s(1.0, 0.45);
  for (auto _ : state)
    benchmark::DoNotOptimize(targetTruth(s.scene.target, s.scene.placement, s.wMc, s.cam));
}
BENCHMARK(BM_GroundTruth)->Repetitions(5)->ReportAggregatesOnly();

}  // namespace
}  // namespace visgrasp

BENCHMARK_MAIN();
