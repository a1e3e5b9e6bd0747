#pragma once
// The simulated world: the robot (base, arm, gripper, encoders) and the target, stepped in time.
// Deterministic; time comes in as an argument. The simulated robot behind the in-process and the
// serial robot interfaces, and the ground truth for the camera.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "config/models.h"
#include "control/kinematics.h"
#include "sim/target_truth.h"
#include "vision/target_spec.h"

namespace visgrasp {

// How the target moves on the floor plane (x, z of its axis; its height never changes).
struct TargetMotion {
  enum class Kind { Static, Velocity, Path } kind = Kind::Static;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s in (x, z), Kind::Velocity
  std::vector<Eigen::Vector2d> path;                   // waypoints (x, z) after the start, Path
  double speed = 0.0;                                  // m/s along the path
  double start_time = 0.0;                             // s: static before
  bool loop = false;                                   // path: back to the start and again
};

// The gripper: jaws in front of the camera; the can is caught when, at the end of closing, its
// axis lies within `capture_radius` (plan view) of the jaw centre and the jaws' height is on
// the can.
struct GripperGeometry {
  double reach = 0.10;           // jaw centre, horizontally ahead of the camera centre, m
  double drop = 0.0;             // jaw centre below the camera centre, m
  double capture_radius = 0.02;  // m
};

struct WorldConfig {
  RobotModel robot;  // the true robot: what moves
  // What the robot's counts are read with (the configured profile: wheel radius and track,
  // counts per revolution): joint angles and odometry as the robot reports them. Unset: `robot`.
  std::optional<RobotModel> reading;
  BasePose start_base;
  ArmState start_arm;
  TargetSpec target;
  TargetPlacement target_start;
  TargetMotion motion;
  GripperGeometry gripper;
};

// Exact state of the simulated robot (truth) and what its sensors report.
struct RobotTruth {
  BasePose base;
  ArmState arm;
  double v = 0, w = 0;                // actual base speeds after acceleration limits
  double dtheta1 = 0, dtheta2 = 0;    // actual joint rates (first-order lag)
  double wheel_left = 0, wheel_right = 0;  // wheel angles, rad
};

struct RobotSensors {
  long long wheel_counts[2] = {0, 0};  // left, right encoder counts
  long long joint_counts[2] = {0, 0};  // theta1, theta2 encoder counts
  ArmState arm;                        // joint angles from the counts, rad
  BasePose odometry;                   // base pose from the wheel counts, {W}
  GripperState gripper = GripperState::Open;
  bool joint_fault = false;            // a joint was driven into its hard stop
};

class World {
 public:
  explicit World(const WorldConfig& config);

  // Velocity command, held until the next one. Non-finite values command a stop.
  void command(const Command& u);
  void gripper(bool close);
  // Advances time by dt (s): base unicycle integrated exactly (arc), speed and acceleration
  // limits, joints with a first-order lag and limits, gripper timing, target motion, encoders.
  void step(double dt);

  double time() const { return time_; }
  const RobotTruth& truth() const { return truth_; }
  const RobotSensors& sensors() const { return sensors_; }
  const Command& commanded() const { return command_; }
  TargetPlacement target() const;             // now
  TargetPlacement targetAt(double t) const;  // at time t
  Pose cameraPose() const;                   // wMc, truth
  const WorldConfig& config() const { return config_; }
  // Jaw centre in {W}, truth.
  Eigen::Vector3d jawCenter() const;

 private:
  WorldConfig config_;
  double time_ = 0.0;
  Command command_ = Command::Zero();
  bool close_ = false;
  double gripper_progress_ = 0.0;  // 0 open .. 1 closed
  bool holding_ = false;
  Eigen::Vector3d held_offset_ = Eigen::Vector3d::Zero();  // target axis in the jaw frame
  RobotTruth truth_;
  RobotSensors sensors_;
  long long last_wheel_counts_[2] = {0, 0};
};

// The joint angles an arm at `arm` reports: counts of the true encoders (`robot`), read with
// the counts per revolution of `reading`.
ArmState jointReading(const RobotModel& robot, const RobotModel& reading, const ArmState& arm);

// Exact unicycle motion for constant (v, w) over time t (an arc; a line when w = 0).
BasePose integrateUnicycle(const BasePose& p, double v, double w, double t);

}  // namespace visgrasp
