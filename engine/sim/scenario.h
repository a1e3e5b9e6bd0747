#pragma once
// A simulation scenario (YAML, docs/scenarios.md): robot start, target and its motion, how the
// desired features are taken, and any parameter overrides (law, gains, camera, noise...).
#include <Eigen/Core>
#include <string>

#include "config/params.h"
#include "sim/target_truth.h"
#include "sim/world.h"
#include "vision/detector.h"

namespace visgrasp {

// The desired features of one behaviour, taken as the thesis does: the robot at its start
// frame with the arm at (theta1, theta2), the target `distance` ahead of the camera (plan
// distance from the camera centre to the target's axis), at the scenario target's height.
struct DesiredCapture {
  double distance = 1.0;  // m
  ArmState arm;
  Eigen::Vector4d features = Eigen::Vector4d::Constant(NAN);  // captured [tl, br], px
  Eigen::Vector2d depths = Eigen::Vector2d::Constant(NAN);    // true depths at capture, m
  double tilt = 0.0;                                          // theta1 + theta2 at capture
  bool enabled = false;
  // Alternatively the camera pose: height below the target's reference point and tilt; the arm
  // angles then follow from the kinematics (armForCamera).
  bool solve_arm = false;
  double camera_height = 0.0, camera_tilt = 0.0;
};

// The world is not the model: `params` (robot.*, camera.*) and `target` are what the operator
// configured, what the controller, its depth estimate, prediction and feedforward use; `world`,
// `camera` and `lens` are the true robot, camera and can, the model changed by world.* (all zero:
// the model exactly).
struct Scenario {
  std::string path, name, description;
  ParamSet params;  // defaults, then the families the file sets (far., near., sim., render. ...)
  double duration = 30.0;    // s
  double frame_rate = 30.0;  // frames/s
  unsigned seed = 1;
  TargetSpec target;         // the target as its spec file says (the model)
  WorldConfig world;         // true robot, start, true target, motion, gripper
  CameraModel camera;        // the true camera
  vision::Lens lens;         // its true lens distortion
  double support_y = 0.45;   // top of what the can stands on, {W}
  DesiredCapture far, near;

  double dt() const { return 1.0 / frame_rate; }
};

// Reads a scenario file; throws ConfigError naming the file, the key and the reason. Target
// spec paths are relative to the scenario's folder, then to resources/targets.
Scenario loadScenario(const std::string& path);
// The true robot, camera, lens and can from the model (params, target) and world.*; the frame
// rate from sim.frame_rate when set.
void applyWorld(Scenario& s);
// Rebuilds what depends on params (applyWorld, gripper, desired features) after overrides;
// reads the photo textures (render.*_texture), throwing ConfigError for one it cannot read.
void finalizeScenario(Scenario& s);
// Takes the desired features of `capture` as an operator teaches them: in the true world (robot,
// camera, can) at the grasp pose, the corners as the model's camera reads them, the tilt as the
// encoders report it. Throws ConfigError (with `where`) when the target is not fully in view.
void captureDesired(const Scenario& s, DesiredCapture& capture, const std::string& where);
// How the model reads the true camera's pixels: a true pinhole point [u v ...] through the true
// lens, then undistorted with the model's camera and lens.
struct PixelReading {
  explicit PixelReading(const Scenario& s);
  Eigen::Vector4d operator()(const Eigen::Vector4d& true_px) const;
  CameraModel truth, model;
  vision::Lens truth_lens, model_lens;
};

}  // namespace visgrasp
