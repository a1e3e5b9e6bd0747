#pragma once
// A closed-loop simulated run of a scenario, faster than real time and deterministic for a seed:
// world -> camera (ideal or rendered + detector) -> behaviours and IBVS law -> command, one tick
// per frame.
#include <string>
#include <vector>

#include "behavior/arbiter.h"
#include "behavior/tick_record.h"
#include "sim/scenario.h"

namespace visgrasp {

struct RunSummary {
  std::string outcome;             // "reached", "grasped", "missed", "target_lost", "timeout"...
  bool converged = false;          // reached the far goal (approach runs) or grasped
  double time_to_converge = NAN;   // s: when the goal threshold was met (grasp started)
  double time_to_grasp = NAN;      // s: when the gripper held the can
  double final_error_px = NAN;     // last ||f_d - f||_1 of the behaviour in use, px
  double max_overshoot = 0.0;      // largest arm-joint overshoot or undershoot, rad
  double overshoot_theta1 = 0.0, overshoot_theta2 = 0.0;  // rad
  double final_distance = NAN;     // camera centre to the target's axis (plan), m
  double duration = 0.0;           // simulated s
  long ticks = 0;
  long frames_without_detection = 0;
  long frames_dropped = 0;         // lost frames (world.frame_drop): no tick
  std::string law;
};

// Largest excursion of each joint beyond its final value away from its start (overshoot) or
// opposite to the motion (undershoot), over the approach ticks, rad.
void measureOvershoot(const std::vector<TickRecord>& ticks, RunSummary& summary);

struct RunResult {
  std::vector<TickRecord> ticks;
  std::vector<BehaviorEvent> events;
  RunSummary summary;
};

// Runs the scenario until its outcome (reached, grasped, missed, lost) or its duration.
RunResult runScenario(const Scenario& scenario);

}  // namespace visgrasp
