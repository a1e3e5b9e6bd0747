// Speed of the simulated camera's rendered mode: one 640x480 frame, single thread, medians.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include "sim/render.h"
#include "sim/scenario.h"
#include "sim/sim_run.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

// The default scene (parameters render.*): can on a support at (0.05, z) in {W}, seen from the
// robot's camera at the start pose with the arm level, looking slightly down (the camera is at
// z = 0.62, 0.2 m above the floor), or from `eye` looking at the can.
struct Setup {
  ParamSet params;
  CameraModel cam;
  RenderScene scene;
  Pose wMc;
  Setup(double z, double support_y, const Eigen::Vector3d* eye = nullptr)
      : cam(CameraModel::fromParams(params)) {
    const RobotModel robot = RobotModel::fromParams(params);
    scene = makeRenderScene(params, defaultTargetSpec(), 0.05, z, 0.3, support_y);
    wMc = cameraInWorld(robot, BasePose{0, 0, 0}, ArmState{-0.15, 0.0});
    if (eye) {  // look at the can's reference point (no roll)
      const Eigen::Vector3d f = (scene.placement.center_w - *eye).normalized();
      const Eigen::Vector3d x = Eigen::Vector3d(0, 1, 0).cross(f).normalized();
      wMc.R << x, f.cross(x), f;
      wMc.t = *eye;
    }
  }
};

// Frames of the view s (blur: sub-frames), every one rendered in full (moving: the camera
// alternates between two poses 1 nm apart, as a renderer reuses the radiance of a repeated view),
// or a still camera's frames (the same view again: only the noise is new).
void renderFrame(benchmark::State& state, const Setup& s, int blur, bool moving = true) {
  RenderOptions opt = RenderOptions::fromParams(s.params);
  opt.blur_samples = blur;
  opt.exposure_fraction = 1.0 / 3;
  Pose poses[2] = {s.wMc, s.wMc};
  poses[1].t.x() += 1e-9;
  Renderer renderer;
  std::mt19937 rng(1);
  cv::Mat img;
  int k = 0;
  for (auto _ : state) {
    Pose previous = poses[k];
    previous.t.z() -= 0.015;  // 15 mm per frame: 5 mm during an exposure of 1/3 of the frame
    renderer.render(s.scene, s.cam, poses[k], opt, rng, img, blur > 1 ? &previous : nullptr);
    benchmark::DoNotOptimize(img.data);
    k = moving ? 1 - k : k;
  }
  state.SetItemsProcessed(state.iterations());
}

// Can on the floor 0.38 m ahead of the camera (the far features' range).
void BM_RenderFar(benchmark::State& st) {
  renderFrame(st, Setup(1.0, 0.45), 1);
}
// Table 0.33 m high around and behind the camera (its legs and underside in view), no can.
void BM_RenderNear(benchmark::State& st) {
  renderFrame(st, Setup(0.3, 0.45 - 0.33), 1);
}
void BM_RenderBlur4(benchmark::State& st) {
  renderFrame(st, Setup(1.0, 0.45), 4);
}
// Can on the floor 0.2 m ahead, filling much of the image (the near features' range).
void BM_RenderNearCan(benchmark::State& st) {
  const Eigen::Vector3d eye(0.0, 0.3, 0.62);
  renderFrame(st, Setup(0.82, 0.45, &eye), 1);
}
// Can on a table 0.33 m high seen from above, 0.6 m away: the table top fills the lower image.
void BM_RenderTable(benchmark::State& st) {
  const Eigen::Vector3d eye(0.0, -0.05, 0.3);
  renderFrame(st, Setup(0.9, 0.45 - 0.33, &eye), 1);
}
// The near view from a camera that holds still (the robot waiting, the gripper closing).
void BM_RenderStillCamera(benchmark::State& st) {
  const Eigen::Vector3d eye(0.0, 0.3, 0.62);
  renderFrame(st, Setup(0.82, 0.45, &eye), 1, false);
}

// The far view with the looks of a realistic batch run: photos on the floor and the wall
// (visp-images-data), highlights on the can. Compare with BM_RenderFar.
void BM_RenderFarLooks(benchmark::State& st) {
  Setup s(1.0, 0.45);
  const std::string dir = "/usr/share/visp-images-data/ViSP-images/";
  try {
    s.params.setFromText("render.floor_texture", dir + "Klimt/Klimt.png", "bench");
    s.params.setFromText("render.wall_texture", dir + "mbt-depth/castel/chateau.ppm", "bench");
    s.params.set("render.gloss_metal", 0.6);
    s.params.set("render.gloss_print", 0.1);
    s.scene = makeRenderScene(s.params, defaultTargetSpec(), 0.05, 1.0, 0.3, 0.45);
  } catch (const ConfigError& e) {
    st.SkipWithError(e.what());  // visp-images-data not installed
    return;
  }
  renderFrame(st, s, 1);
}

BENCHMARK(BM_RenderFar)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_RenderFarLooks)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly();
BENCHMARK(BM_RenderNear)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_RenderBlur4)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_RenderNearCan)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_RenderTable)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_RenderStillCamera)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly();

// Every frame of the demo's grasp (resources/scenarios/demo.yaml, rendered camera): from 1.3 m
// to the can between the fingers, 326 frames. 1000 / items_per_second = the mean cost in ms of a
// rendered frame over a run (the run is simulated once, with the rendered camera, to get its
// camera poses).
struct DemoRun {
  Scenario sc = loadScenario(std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/demo.yaml");
  CameraModel cam = CameraModel::fromParams(sc.params);
  RenderScene scene;
  std::vector<Pose> poses;
  DemoRun() {
    const TargetPlacement& p = sc.world.target_start;
    scene = makeRenderScene(sc.params, sc.world.target, p.center_w.x(), p.center_w.z(), p.yaw,
                            sc.support_y);
    // The ticks hold the measured (quantised) arm angles, which repeat while the true ones, that
    // the run renders from, still creep: 1 nm between consecutive poses keeps a renderer from
    // reusing a frame that the run renders.
    for (const TickRecord& r : runScenario(sc).ticks) {
      poses.push_back(cameraInWorld(sc.world.robot, r.base, r.arm));
      poses.back().t.x() += double(poses.size() % 2) * 1e-9;
    }
  }
};

void BM_RenderDemoRun(benchmark::State& state) {
  static const DemoRun run;
  const RenderOptions opt = RenderOptions::fromParams(run.sc.params);
  Renderer renderer;
  std::mt19937 rng(1);
  cv::Mat img;
  for (auto _ : state)
    for (const Pose& wMc : run.poses) {
      renderer.render(run.scene, run.cam, wMc, opt, rng, img);
      benchmark::DoNotOptimize(img.data);
    }
  state.SetItemsProcessed(state.iterations() * int64_t(run.poses.size()));  // frames per second
}
BENCHMARK(BM_RenderDemoRun)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();

void BM_GroundTruth(benchmark::State& state) {
  Setup s(1.0, 0.45);
  for (auto _ : state)
    benchmark::DoNotOptimize(targetTruth(s.scene.target, s.scene.placement, s.wMc, s.cam));
}
BENCHMARK(BM_GroundTruth)->Repetitions(5)->ReportAggregatesOnly();

}  // namespace
}  // namespace visgrasp

BENCHMARK_MAIN();
