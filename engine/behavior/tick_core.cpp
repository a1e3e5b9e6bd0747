#include "behavior/tick_core.h"

namespace visgrasp {

namespace {
Eigen::Vector4d tlbr(const vision::Features& f) { return {f.tl.x, f.tl.y, f.br.x, f.br.y}; }

Eigen::Vector2d depthsOf(const vision::Features& f, const std::string& mode, const CornerSet* truth) {
  if (mode == "true" && truth) return truth->depths();
  if (mode == "points") return {f.depth_tl, f.depth_br};
  return {f.depth, f.depth};
}
}  // namespace

Perception perceptionFromDetection(const vision::Detection& det, const std::string& depth_mode,
                                   const TargetTruth* truth) {
  Perception p;
  p.id = det.id;
  if (det.status != vision::DetectStatus::Ok) return p;
  p.far_found = det.far.found;
  p.near_found = det.near.found;
  if (p.far_found) {
    p.far = tlbr(det.far);
    p.far_depths = depthsOf(det.far, depth_mode, truth ? &truth->far : nullptr);
  }
  if (p.near_found) {
    p.near = tlbr(det.near);
    p.near_depths = depthsOf(det.near, depth_mode, truth ? &truth->near : nullptr);
  }
  return p;
}

TickRecord makeTickRecord(double time, long frame, const Perception& seen, const Decision& d,
                          const RobotFeedback& robot, const TargetTruth* truth) {
  TickRecord r;
  r.time = time;
  r.frame = frame;
  r.far_found = seen.far_found;
  r.near_found = seen.near_found;
  if (seen.far_found) r.far = seen.far;
  if (seen.near_found) r.near = seen.near;
  const bool near = d.behavior == Behavior::ApproachNear || d.behavior == Behavior::Grasp;
  if (truth) {
    r.depth_true = near ? truth->near.depths() : truth->far.depths();
    r.target_distance = truth->axis_distance;
  }
  r.arm = robot.arm;
  r.base = robot.odometry;
  r.behavior = d.behavior;
  r.features = d.features;
  r.desired = d.desired;
  r.depth_est = d.depths;
  r.tilt_desired = d.tilt_desired;
  r.u = d.u;
  if (d.features.allFinite()) {
    r.status = d.control.status;
    r.cond = d.control.cond;
    r.damping = d.control.damping;
    r.error_norm1 = d.control.error_norm1;
  }
  return r;
}

}  // namespace visgrasp
