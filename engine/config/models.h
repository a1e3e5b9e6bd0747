#pragma once
// The robot and camera models, read from a ParamSet (SI units throughout).
#include "config/params.h"

namespace visgrasp {

// Two-wheel base, 2-joint arm in the vertical plane, camera on the last link (docs/control.md, frames and kinematics).
struct RobotModel {
  double L1 = 0.40, L2 = 0.25, L3 = 0.15;            // m
  double theta_x = 0.0;                              // camera mounting yaw about its Y axis, rad
  // Camera mounting pitch about its X axis, rad: not a profile key (a profile's camera is level
  // on its link); the simulated world's mounting error (world.mount_pitch).
  double mount_pitch = 0.0;
  double shoulder_height = 0.45;                     // shoulder axis above the floor, m
  double wheel_base = 0.40, wheel_radius = 0.075;    // m
  double theta1_min = -0.5236, theta1_max = 0.5236;  // rad
  double theta2_min = -1.5708, theta2_max = 1.5708;  // rad
  double v_max = 0.3, w_max = 1.0;                   // m/s, rad/s
  double dtheta1_max = 0.8, dtheta2_max = 1.0;       // rad/s
  double v_accel_max = 0.5, w_accel_max = 2.0;       // m/s^2, rad/s^2
  double joint_accel_max = 3.0;                      // rad/s^2
  double joint_time_constant = 0.05;                 // first-order lag of the joint servos, s
  int wheel_encoder_cpr = 4096, joint_encoder_cpr = 4096;  // counts per revolution
  double gripper_time = 0.8;                               // open or close, s

  static RobotModel fromParams(const ParamSet& p);
};

// Pinhole camera in pixels: lambda_x = f/s_x, lambda_y = f/s_y, principal point (cx, cy).
struct CameraModel {
  double lx = 580.12, ly = 596.16;  // px
  double cx = 319.5, cy = 239.5;    // px, from the top-left pixel's centre
  int width = 640, height = 480;    // px

  static CameraModel fromParams(const ParamSet& p);
  bool operator==(const CameraModel&) const = default;
};

}  // namespace visgrasp
