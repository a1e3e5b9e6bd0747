#include "sim/sim_run.h"

#include <algorithm>
#include <cmath>

#include "behavior/closed_loop.h"
#include "sim/sim_camera.h"

namespace visgrasp {

void measureOvershoot(const std::vector<TickRecord>& all, RunSummary& summary) {
  std::vector<const TickRecord*> ticks;
  for (const auto& t : all)
    if (t.behavior == Behavior::ApproachFar || t.behavior == Behavior::ApproachNear)
      ticks.push_back(&t);
  if (ticks.empty()) return;
  auto one = [&](auto angle) {
    const double start = angle(*ticks.front()), end = angle(*ticks.back());
    const double dir = end >= start ? 1.0 : -1.0;
    double worst = 0;
    for (const TickRecord* t : ticks) {
      const double a = angle(*t);
      worst = std::max(worst, (a - end) * dir);    // beyond the final value
      worst = std::max(worst, (start - a) * dir);  // the wrong way first
    }
    return worst;
  };
  summary.overshoot_theta1 = one([](const TickRecord& t) { return t.arm.theta1; });
  summary.overshoot_theta2 = one([](const TickRecord& t) { return t.arm.theta2; });
  summary.max_overshoot = std::max(summary.overshoot_theta1, summary.overshoot_theta2);
}

RunResult runScenario(const Scenario& sc) {
  RunResult result;
  WorldRobot robot(sc.world, sc.params.get("world.latency"));
  const WorldPoses poses(robot.world());
  SimRig rig = makeSimRig(sc, poses, false);
  const BehaviorConfig bc = BehaviorConfig::fromParams(sc.params);
  Arbiter arbiter(RobotModel::fromParams(sc.params), CameraModel::fromParams(sc.params), bc);
  arbiter.setDesired(scenarioDesired(sc));
  ClosedLoop loop(*rig.frames, *rig.perceiver, &robot, arbiter);

  const double dt = sc.dt();
  const long n = std::lround(sc.duration / dt);
  RunSummary& sum = result.summary;
  sum.law = lawName(bc.far.law);
  sum.outcome = "timeout";
  double idle_since = -1;
  bool ever_approached = false;

  for (long i = 0; i <= n; ++i) {
    TickResult t = loop.tick(SafetyInputs{}, robot.world().time(), dt, i);
    if (t.frame_result == FrameProvider::Result::Dropped) {
      ++sum.frames_dropped;
      continue;
    }
    if (!t.seen.far_found && !t.seen.near_found) ++sum.frames_without_detection;
    for (auto& e : t.events) result.events.push_back(std::move(e));
    const TickRecord& r = t.record;
    const Decision& d = t.decision;
    if (d.behavior == Behavior::ApproachFar || d.behavior == Behavior::ApproachNear)
      ever_approached = true;
    if (std::isfinite(r.error_norm1)) sum.final_error_px = r.error_norm1;
    if (d.behavior == Behavior::Grasp && std::isnan(sum.time_to_converge))
      sum.time_to_converge = r.time;
    result.ticks.push_back(r);

    if (d.outcome != Outcome::Running) {
      sum.outcome = outcomeName(d.outcome);
      if (d.outcome == Outcome::Reached) sum.time_to_converge = r.time;
      if (d.outcome == Outcome::Grasped) sum.time_to_grasp = r.time;
      break;
    }
    // Lost for good: idle for two seconds after having approached.
    if (d.behavior == Behavior::Idle && ever_approached) {
      if (idle_since < 0) idle_since = r.time;
      if (r.time - idle_since > 2.0) {
        sum.outcome = outcomeName(Outcome::TargetLost);
        break;
      }
    } else {
      idle_since = -1;
    }
  }
  sum.converged = sum.outcome == "reached" || sum.outcome == "grasped";
  const TickRecord& last = result.ticks.back();
  sum.final_distance = last.target_distance;
  sum.duration = last.time;
  sum.ticks = long(result.ticks.size());
  measureOvershoot(result.ticks, sum);
  return result;
}

}  // namespace visgrasp
