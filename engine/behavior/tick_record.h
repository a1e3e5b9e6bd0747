#pragma once
// What one engine tick did, as plain values: the row of telemetry.csv, the source of every plot,
// and the core of the snapshot the GUI shows. Written by the tick, read by observers.
#include <Eigen/Core>
#include <string>

#include "control/control_law.h"

namespace visgrasp {

enum class Behavior { Idle, Search, ApproachFar, ApproachNear, Grasp, Avoid, Safety, Done };
const char* behaviorName(Behavior b);  // "idle", "search", "approach_far", ...

struct TickRecord {
  double time = 0.0;                  // s since the run started
  long frame = 0;                     // frame number
  bool far_found = false, near_found = false;
  Eigen::Vector4d far = Eigen::Vector4d::Constant(NAN);   // detected/ideal far features, px
  Eigen::Vector4d near = Eigen::Vector4d::Constant(NAN);  // near features, px
  Eigen::Vector4d features = Eigen::Vector4d::Constant(NAN);  // the features the law used, px
  Eigen::Vector4d desired = Eigen::Vector4d::Constant(NAN);   // their targets, px
  Eigen::Vector2d depth_est = Eigen::Vector2d::Constant(NAN);   // m, as the law used them
  Eigen::Vector2d depth_true = Eigen::Vector2d::Constant(NAN);  // m, simulation only
  Command u = Command::Zero();         // command sent [v_B, w_B, dtheta1, dtheta2]
  ArmState arm;                       // measured joint angles, rad
  double tilt_desired = NAN;          // rad
  BasePose base;                      // odometry (simulation: true pose), m, rad
  double target_distance = NAN;       // camera to target axis, m (simulation: truth)
  Behavior behavior = Behavior::Idle;
  ControlStatus status = ControlStatus::Ok;
  double cond = NAN;
  double damping = 0.0;
  double error_norm1 = NAN;           // ||f_d - f||_1, px
};

}  // namespace visgrasp
