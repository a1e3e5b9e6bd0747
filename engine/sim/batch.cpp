#include "sim/batch.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace visgrasp {

namespace {
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * double(v.size() - 1);
  const size_t i = size_t(std::floor(pos));
  const double f = pos - double(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}
}  // namespace

std::vector<Scenario> makeBatch(const Scenario& base, const BatchOptions& o) {
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * U(rng); };
  const RobotModel& robot = base.world.robot;
  const double floor_y = robot.shoulder_height;
  std::vector<Scenario> out;
  out.reserve(size_t(o.count));
  for (int draw = 0; int(out.size()) < o.count && draw < 10 * o.count; ++draw) {
    const int i = int(out.size());
    Scenario s = base;
    s.name = base.name + "-batch-" + std::to_string(i);
    s.seed = o.seed * 100003u + unsigned(draw);
    const TargetSpec& spec = s.world.target;
    // A table the arm can reach: the camera level with the pattern centre at the grasp.
    double table = 0, centre_y = 0;
    for (int tries = 0; tries < 100; ++tries) {
      table = in(0.0, floor_y - 0.05);
      centre_y = floor_y - table - spec.can_height + spec.referenceBelowCanTop();
      if (armForCamera(robot, centre_y, 0.0)) break;
    }
    const auto arm = armForCamera(robot, centre_y, 0.0);
    if (!arm) continue;
    s.world.start_arm = *arm;
    s.world.start_base = {};
    // Target ahead of the camera at the start, at a distance and bearing.
    const Pose wMc = cameraInWorld(robot, s.world.start_base, *arm);
    const double d = in(o.min_distance, o.max_distance);
    const double bearing = in(-o.max_bearing, o.max_bearing);
    const double x = wMc.t.x() + d * std::sin(bearing), z = wMc.t.z() + d * std::cos(bearing);
    s.support_y = floor_y - table;
    s.world.target_start = placeOnSupport(spec, x, z, s.support_y, in(-M_PI, M_PI));
    s.world.motion = {};
    if (U(rng) < o.moving_share) {
      s.world.motion.kind = TargetMotion::Kind::Velocity;
      const double speed = in(0.01, 0.03) * (U(rng) < 0.5 ? -1 : 1);
      s.world.motion.velocity = {speed * std::cos(bearing), -speed * std::sin(bearing)};  // sideways
    }
    s.far.enabled = s.near.enabled = true;
    s.far.solve_arm = s.near.solve_arm = true;
    s.far.camera_height = s.near.camera_height = 0.0;
    s.far.camera_tilt = s.near.camera_tilt = 0.0;
    s.far.distance = 0.30;
    s.near.distance = 0.15;
    s.duration = std::max(30.0, d / robot.v_max * 3 + 15);
    try {
      finalizeScenario(s);
    } catch (const ConfigError&) {
      continue;  // a draw whose goal is out of view: draw again (counts stay deterministic)
    }
    out.push_back(std::move(s));
  }
  return out;
}

LawStats summarizeBatch(const std::string& law, const std::vector<BatchRun>& runs) {
  LawStats st;
  st.law = law;
  std::vector<double> times, overshoots;
  for (const auto& r : runs) {
    ++st.runs;
    const bool ok = r.summary.outcome == "grasped";
    (r.moving ? st.moving_runs : st.static_runs)++;
    if (ok) {
      ++st.grasped;
      (r.moving ? st.moving_grasped : st.static_grasped)++;
      times.push_back(r.summary.time_to_grasp);
    } else {
      st.failures[r.summary.outcome]++;
    }
    overshoots.push_back(r.summary.max_overshoot);
  }
  st.median_time_to_grasp = quantile(times, 0.5);
  st.p95_time_to_grasp = quantile(times, 0.95);
  st.median_overshoot = quantile(overshoots, 0.5);
  st.max_overshoot = overshoots.empty() ? NAN : *std::max_element(overshoots.begin(), overshoots.end());
  return st;
}

}  // namespace visgrasp
