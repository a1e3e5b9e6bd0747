#pragma once
// The pieces of one tick shared by the simulator's runs and the engine: what the vision saw as
// the behaviours' Perception, and the TickRecord of a decision.
#include <string>

#include "behavior/arbiter.h"
#include "behavior/tick_record.h"
#include "config/types.h"
#include "vision/detector.h"

namespace visgrasp {

// Which depths the law gets (parameter sim.depth): "width" both points at the depth from the
// pattern width (3.2), "points" per point from the detector's four corners, "true" the
// simulator's ground truth (falls back to "width" when there is none).
Perception perceptionFromDetection(const vision::Detection& det, const std::string& depth_mode,
                                   const TargetTruth* truth);

// The record of one tick.
TickRecord makeTickRecord(double time, long frame, const Perception& seen, const Decision& d,
                          const RobotFeedback& robot, const TargetTruth* truth);

}  // namespace visgrasp
