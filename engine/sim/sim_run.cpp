#include "sim/sim_run.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace visgrasp {

double depthFromWidth(const Eigen::Vector4d& far, double lx, double diameter) {
  const double width = far[2] - far[0];
  return width > 0.5 ? lx * diameter / width : NAN;
}

void measureOvershoot(const std::vector<TickRecord>& ticks, RunSummary& summary) {
  if (ticks.empty()) return;
  auto one = [&](auto angle) {
    const double start = angle(ticks.front()), end = angle(ticks.back());
    const double dir = end >= start ? 1.0 : -1.0;
    double worst = 0;
    for (const auto& t : ticks) {
      const double a = angle(t);
      worst = std::max(worst, (a - end) * dir);    // beyond the final value
      worst = std::max(worst, (start - a) * dir);  // the wrong way first
    }
    return worst;
  };
  summary.overshoot_theta1 = one([](const TickRecord& t) { return t.arm.theta1; });
  summary.overshoot_theta2 = one([](const TickRecord& t) { return t.arm.theta2; });
  summary.max_overshoot = std::max(summary.overshoot_theta1, summary.overshoot_theta2);
}

RunResult runApproach(const Scenario& sc) {
  RunResult result;
  World world(sc.world);
  const CameraModel cam = CameraModel::fromParams(sc.params);
  const LawConfig law = LawConfig::fromParams(sc.params, "far");
  IbvsController controller(sc.world.robot, cam, law);
  std::mt19937 rng(sc.seed);
  const IdealOptions ideal{sc.params.get("sim.ideal_noise_px"), sc.params.get("sim.ideal_dropout")};
  const bool true_depth = sc.params.getChoice("sim.depth") == "true";
  const double threshold = sc.params.get("far.threshold");
  const double dt = sc.dt();
  const long n = std::lround(sc.duration / dt);
  RunSummary& sum = result.summary;
  sum.law = lawName(law.law);
  sum.outcome = "timeout";
  int lost = 0;

  for (long i = 0; i <= n; ++i) {
    TickRecord r;
    r.time = world.time();
    r.frame = i;
    const TargetPlacement target = world.target();
    const Pose wMc = world.cameraPose();
    const TargetTruth truth = targetTruth(sc.world.target, target, wMc, cam);
    const IdealFeatures seen = idealFeatures(truth, ideal, rng);
    r.far_found = seen.far_ok;
    r.near_found = seen.near_ok;
    if (seen.far_ok) r.far = seen.far;
    if (seen.near_ok) r.near = seen.near;
    r.depth_true = truth.far.depths();
    r.target_distance = truth.axis_distance;
    r.arm = world.sensors().arm;
    r.base = world.truth().base;
    r.desired = sc.far.features;
    r.tilt_desired = sc.far.tilt;
    r.behavior = Behavior::ApproachFar;

    Command u = Command::Zero();
    if (seen.far_ok) {
      lost = 0;
      r.features = seen.far;
      const double z = depthFromWidth(seen.far, cam.lx, sc.world.target.diameter);
      r.depth_est = true_depth ? truth.far.depths() : Eigen::Vector2d(z, z);
      ControlInput in;
      in.features = seen.far;
      in.desired = sc.far.features;
      in.depths = r.depth_est;
      in.arm = r.arm;
      in.tilt_desired = sc.far.tilt;
      in.time = r.time;
      in.dt = dt;
      const ControlOutput out = controller.step(in);
      u = out.u;
      r.status = out.status;
      r.cond = out.cond;
      r.damping = out.damping;
      r.error_norm1 = out.error_norm1;
      if (out.error_norm1 < threshold) {
        u.setZero();
        r.behavior = Behavior::Done;
        sum.converged = true;
        sum.time_to_converge = r.time;
        sum.outcome = "converged";
      }
    } else if (++lost > int(sc.frame_rate)) {
      sum.outcome = "target_lost";
      r.behavior = Behavior::Safety;
    }
    r.u = u;
    result.ticks.push_back(r);
    if (sum.converged || sum.outcome == "target_lost") break;
    world.command(u);
    world.step(dt);
  }
  const TickRecord& last = result.ticks.back();
  sum.final_error_px = last.error_norm1;
  sum.final_distance = last.target_distance;
  sum.duration = last.time;
  sum.ticks = long(result.ticks.size());
  measureOvershoot(result.ticks, sum);
  return result;
}

}  // namespace visgrasp
