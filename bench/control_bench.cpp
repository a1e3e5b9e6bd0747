// One control step (build J + solve + limits) per law, and the Jacobian alone.
#include <benchmark/benchmark.h>

#include "control/control_law.h"

namespace visgrasp {
namespace {

ControlInput sampleInput() {
  ControlInput in;
  in.features = {300, 200, 360, 262};
  in.desired = {290, 190, 372, 272};
  in.depths = {1.0, 1.05};
  in.arm = {0.1, -0.2};
  in.tilt_desired = -0.1;
  return in;
}

void BM_FeatureJacobian(benchmark::State& state) {
  const RobotModel m;
  const CameraModel cam;
  const ControlInput in = sampleInput();
  for (auto _ : state) {
    auto fj = featureJacobian(m, cam, in.arm, centerFeatures(in.features, cam), in.depths);
    benchmark::DoNotOptimize(fj);
  }
}
BENCHMARK(BM_FeatureJacobian);

void BM_ControlStep(benchmark::State& state) {
  LawConfig cfg;
  cfg.law = static_cast<Law>(state.range(0));
  state.SetLabel(lawName(cfg.law));
  IbvsController c(RobotModel{}, CameraModel{}, cfg);
  ControlInput in = sampleInput();
  for (auto _ : state) {
    in.time += 1.0 / 30;
    auto out = c.step(in);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_ControlStep)->Arg(int(Law::Thesis))->Arg(int(Law::Dls))->Arg(int(Law::Augmented));

}  // namespace
}  // namespace visgrasp

BENCHMARK_MAIN();
