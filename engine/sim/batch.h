#pragma once
// Randomised batches of grasp scenarios and their statistics per control law
// (visgrasp-cli simulate --batch).
#include <map>
#include <string>
#include <vector>

#include "sim/sim_run.h"

namespace visgrasp {

struct BatchOptions {
  int count = 200;
  unsigned seed = 1;
  double moving_share = 0.25;   // share of moving targets
  double min_distance = 0.3, max_distance = 2.5;  // camera to target axis at the start, m
  double max_bearing = 0.35;    // |bearing| of the target from the optical axis at the start, rad
};

// N scenarios built on `base` (its robot, camera, gains, camera mode): target distance, bearing,
// side (yaw), a table height the arm can reach, and for a share of them a sideways motion.
// Deterministic for options.seed.
std::vector<Scenario> makeBatch(const Scenario& base, const BatchOptions& options);

struct BatchRun {
  bool moving = false;
  RunSummary summary;
};

struct LawStats {
  std::string law;
  int runs = 0, grasped = 0;
  int static_runs = 0, static_grasped = 0, moving_runs = 0, moving_grasped = 0;
  double median_time_to_grasp = NAN, p95_time_to_grasp = NAN;  // s, over grasped runs
  double median_overshoot = NAN, max_overshoot = NAN;          // rad
  std::map<std::string, int> failures;                         // outcome -> count
};

LawStats summarizeBatch(const std::string& law, const std::vector<BatchRun>& runs);

}  // namespace visgrasp
