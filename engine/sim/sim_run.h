#pragma once
// A closed-loop simulated run of a scenario, faster than real time and deterministic for a seed:
// world -> camera -> features -> IBVS law -> command, one tick per frame.
#include <optional>
#include <string>
#include <vector>

#include "behavior/tick_record.h"
#include "sim/scenario.h"

namespace visgrasp {

struct RunSummary {
  bool converged = false;
  double time_to_converge = NAN;   // s, first tick under the threshold
  double final_error_px = NAN;     // ||f_d - f||_1 at the end, px
  double max_overshoot = 0.0;      // largest arm-joint overshoot or undershoot, rad
  double overshoot_theta1 = 0.0, overshoot_theta2 = 0.0;  // rad
  double final_distance = NAN;     // camera centre to the target's axis (plan), m
  double duration = 0.0;           // simulated s
  long ticks = 0;
  std::string law;
  std::string outcome;             // "converged", "timeout", "target_lost", "stopped: ..."
};

// Largest excursion of each joint beyond its final value away from its start (overshoot) or
// opposite to the motion (undershoot), rad.
void measureOvershoot(const std::vector<TickRecord>& ticks, RunSummary& summary);

// Depth of both points from the far pattern's width (3.2): z = lx * diameter / (u_br - u_tl).
double depthFromWidth(const Eigen::Vector4d& far, double lx, double diameter);

struct RunResult {
  std::vector<TickRecord> ticks;
  RunSummary summary;
};

// Runs the approach with the far features alone until the far threshold is reached or the
// scenario's duration is over (until the behaviours take over the whole grasp).
RunResult runApproach(const Scenario& scenario);

}  // namespace visgrasp
