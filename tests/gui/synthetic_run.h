#pragma once
// A plausible run for the plot tests: the real IBVS law (augmented, control_law.h) closing the
// loop on the kinematics alone, far features first, then near ones, then done. Features and
// depths are exact projections; the depth estimate starts 10 % off and converges.
#include <cmath>
#include <vector>

#include "behavior/tick_record.h"
#include "control/control_law.h"

namespace visgrasp::testing {

struct SyntheticRun {
  std::vector<TickRecord> ticks;
  double target_x = 0.0, target_z = 0.0;  // m, on the floor plane
  CameraModel cam;
};

inline SyntheticRun syntheticApproach() {
  SyntheticRun run;
  const RobotModel m;
  const CameraModel& cam = run.cam;
  run.target_x = 0.25;
  run.target_z = 2.0;
  const Eigen::Vector3d c(run.target_x, 0.31, run.target_z);  // centre of the target face
  const Eigen::Vector3d far_tl = c + Eigen::Vector3d(-0.06, -0.06, 0),
                        far_br = c + Eigen::Vector3d(0.06, 0.06, 0);
  const Eigen::Vector3d near_tl = c + Eigen::Vector3d(-0.02, -0.02, 0),
                        near_br = c + Eigen::Vector3d(0.02, 0.02, 0);

  auto look = [&](const BasePose& b, const ArmState& a, const Eigen::Vector3d& p1,
                  const Eigen::Vector3d& p2, Eigen::Vector2d* z) {
    const Pose cMw = cameraInWorld(m, b, a).inverse();
    const Eigen::Vector3d q1 = cMw * p1, q2 = cMw * p2;
    if (z) *z = {q1.z(), q2.z()};
    Eigen::Vector4d f;
    f << projectCentered(q1, cam), projectCentered(q2, cam);
    return uncenterFeatures(f, cam);
  };
  // Goals: the views from 0.7 m (far) and 0.3 m (near) in front of the target, camera level.
  const ArmState goal_far_arm{-0.3, 0.3}, goal_near_arm{-0.45, 0.45};
  const BasePose goal_far{run.target_x, run.target_z - 0.70 - 0.537, 0.0};
  const BasePose goal_near{run.target_x, run.target_z - 0.30 - 0.52, 0.0};
  const Eigen::Vector4d desired_far = look(goal_far, goal_far_arm, far_tl, far_br, nullptr);
  const Eigen::Vector4d desired_near = look(goal_near, goal_near_arm, near_tl, near_br, nullptr);

  LawConfig cfg;
  cfg.law = Law::Augmented;
  cfg.gains.k = Eigen::Vector4d::Constant(0.8);
  cfg.gains.smooth_start = 3.0;  // 1/s: no step at a behaviour switch
  IbvsController law(m, cam, cfg);
  BasePose base{0.0, 0.0, -0.1};
  ArmState arm{0.0, 0.0};
  Behavior behavior = Behavior::ApproachFar;
  const double dt = 1.0 / 30.0;
  double since = 0.0, last_error = INFINITY;
  for (long i = 0; i < 30 * 25; ++i) {
    TickRecord r;
    r.time = i * dt;
    r.frame = i;
    Eigen::Vector2d z_far, z_near;
    r.far = look(base, arm, far_tl, far_br, &z_far);
    auto inside = [&](const Eigen::Vector4d& f) {
      return f.allFinite() && f.minCoeff() >= 0.0 && f[0] < cam.width && f[2] < cam.width &&
             f[1] < cam.height && f[3] < cam.height;
    };
    r.far_found = inside(r.far);
    r.target_distance = z_far.mean();
    r.near = look(base, arm, near_tl, near_br, &z_near);
    r.near_found = r.target_distance < 1.2 && inside(r.near);  // readable close up only
    if (!r.near_found) r.near.setConstant(NAN);
    const bool near = behavior != Behavior::ApproachFar;
    r.features = near ? r.near : r.far;
    r.desired = near ? desired_near : desired_far;
    r.depth_true = near ? z_near : z_far;
    r.depth_est = r.depth_true * (1.0 + 0.1 * std::exp(-r.time / 1.5));
    r.arm = arm;
    r.tilt_desired = 0.0;
    r.base = base;
    r.behavior = behavior;
    if (behavior == Behavior::ApproachFar || behavior == Behavior::ApproachNear) {
      ControlInput in;
      in.features = r.features;
      in.desired = r.desired;
      in.depths = r.depth_est;
      in.arm = arm;
      in.tilt_desired = 0.0;
      in.time = r.time;
      in.dt = dt;
      const ControlOutput o = law.step(in);
      r.u = o.u;
      r.status = o.status;
      r.cond = o.cond;
      r.damping = o.damping;
      r.error_norm1 = o.error_norm1;
    } else {
      if (behavior == Behavior::Grasp) r.u << 0.05, 0.0, 0.0, 0.0;  // drive in and close
      r.error_norm1 = (r.desired - r.features).lpNorm<1>();
    }
    run.ticks.push_back(r);
    // Move (exact unicycle step), then switch behaviours on the error.
    const double h = base.heading;
    base.x += r.u[0] * dt * std::sin(h + 0.5 * r.u[1] * dt);
    base.z += r.u[0] * dt * std::cos(h + 0.5 * r.u[1] * dt);
    base.heading += r.u[1] * dt;
    arm.theta1 += r.u[2] * dt;
    arm.theta2 += r.u[3] * dt;
    // Switch when the error is small or no longer falls (the base cannot move sideways).
    const double progress = last_error - r.error_norm1;
    last_error = r.error_norm1;
    const bool settled = r.error_norm1 < 2.0 || (r.error_norm1 < 20.0 && progress < 0.005);
    if (behavior == Behavior::ApproachFar && settled && r.near_found) {
      behavior = Behavior::ApproachNear;
      law.reset();
      last_error = INFINITY;
    } else if (behavior == Behavior::ApproachNear && settled) {
      behavior = Behavior::Grasp;
      since = r.time;
    } else if (behavior == Behavior::Grasp && r.time - since > 1.5) {
      behavior = Behavior::Done;
      since = r.time;
    } else if (behavior == Behavior::Done && r.time - since > 1.0) {
      break;
    }
  }
  return run;
}

}  // namespace visgrasp::testing
