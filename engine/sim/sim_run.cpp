#include "sim/sim_run.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "behavior/tick_core.h"
#include "sim/render.h"
#include "vision/detector.h"

namespace visgrasp {

void measureOvershoot(const std::vector<TickRecord>& all, RunSummary& summary) {
  std::vector<const TickRecord*> ticks;
  for (const auto& t : all)
    if (t.behavior == Behavior::ApproachFar || t.behavior == Behavior::ApproachNear)
      ticks.push_back(&t);
  if (ticks.empty()) return;
  auto one = [&](auto angle) {
    const double start = angle(*ticks.front()), end = angle(*ticks.back());
    const double dir = end >= start ? 1.0 : -1.0;
    double worst = 0;
    for (const TickRecord* t : ticks) {
      const double a = angle(*t);
      worst = std::max(worst, (a - end) * dir);    // beyond the final value
      worst = std::max(worst, (start - a) * dir);  // the wrong way first
    }
    return worst;
  };
  summary.overshoot_theta1 = one([](const TickRecord& t) { return t.arm.theta1; });
  summary.overshoot_theta2 = one([](const TickRecord& t) { return t.arm.theta2; });
  summary.max_overshoot = std::max(summary.overshoot_theta1, summary.overshoot_theta2);
}

namespace {

// Depth of the two corners of a box as the scenario's depth mode says.
Eigen::Vector2d boxDepths(const std::string& mode, const CornerSet& truth, const Eigen::Vector4d& f,
                          double radius, const CameraModel& cam) {
  if (mode == "true") return truth.depths();
  if (mode == "points") {
    const auto top = vision::silhouetteDepth(truth.tl.px.x(), truth.tr.px.x(), radius, cam.lx,
                                             cam.cx, vision::DepthModel::Cylinder);
    const auto bottom = vision::silhouetteDepth(truth.bl.px.x(), truth.br.px.x(), radius, cam.lx,
                                                cam.cx, vision::DepthModel::Cylinder);
    return {top.left, bottom.right};
  }
  const auto d =
      vision::silhouetteDepth(f[0], f[2], radius, cam.lx, cam.cx, vision::DepthModel::Thesis);
  return {d.left, d.left};
}

}  // namespace

RunResult runScenario(const Scenario& sc) {
  RunResult result;
  World world(sc.world);
  const CameraModel cam = CameraModel::fromParams(sc.params);
  const BehaviorConfig bc = BehaviorConfig::fromParams(sc.params);
  Arbiter arbiter(sc.world.robot, cam, bc);
  DesiredFeatures desired;
  if (sc.far.enabled) {
    desired.far = sc.far.features;
    desired.far_tilt = sc.far.tilt;
  }
  if (sc.near.enabled) {
    desired.near = sc.near.features;
    desired.near_tilt = sc.near.tilt;
  }
  arbiter.setDesired(desired);

  std::mt19937 rng(sc.seed);
  const bool rendered = sc.params.getChoice("sim.camera") == "rendered";
  const std::string depth_mode = sc.params.getChoice("sim.depth");
  const IdealOptions ideal{sc.params.get("sim.ideal_noise_px"), sc.params.get("sim.ideal_dropout")};
  const double radius = sc.world.target.radius();
  const double near_range = sc.params.get("sim.ideal_near_range");
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<vision::Detector> detector;
  RenderScene scene;
  RenderOptions render_opt;
  cv::Mat frame;
  if (rendered) {
    renderer = std::make_unique<Renderer>();
    vision::DetectorConfig dc = vision::DetectorConfig::fromParams(sc.params);
    TargetFamily family;
    family.targets.push_back(sc.world.target);
    dc.family = family;
    detector = std::make_unique<vision::Detector>(dc);
    const TargetPlacement& p = sc.world.target_start;
    scene = makeRenderScene(sc.params, sc.world.target, p.center_w.x(), p.center_w.z(), p.yaw,
                            sc.support_y);
    render_opt = RenderOptions::fromParams(sc.params);
  }

  const double dt = sc.dt();
  const long n = std::lround(sc.duration / dt);
  RunSummary& sum = result.summary;
  sum.law = lawName(bc.far.law);
  sum.outcome = "timeout";
  double idle_since = -1;
  bool ever_approached = false;
  Pose previous_camera = world.cameraPose();

  for (long i = 0; i <= n; ++i) {
    const TargetPlacement target = world.target();
    const Pose wMc = world.cameraPose();
    const TargetTruth truth = targetTruth(sc.world.target, target, wMc, cam);
    Perception seen;
    if (rendered) {
      scene.placement = target;
      renderer->render(scene, cam, wMc, render_opt, rng, frame,
                       render_opt.blur_samples > 1 ? &previous_camera : nullptr);
      detector->setCameraTilt(world.sensors().arm.tilt(), 0.0);  // the encoders' camera pitch
      seen = perceptionFromDetection(detector->detect(frame), depth_mode, &truth);
    } else {
      const IdealFeatures f = idealFeatures(truth, ideal, rng);
      seen.far_found = f.far_ok;
      seen.near_found = f.near_ok && truth.axis_distance <= near_range;
      seen.id = sc.world.target.id;
      if (f.far_ok) {
        seen.far = f.far;
        seen.far_depths = boxDepths(depth_mode, truth.far, f.far, radius, cam);
      }
      if (seen.near_found) {
        seen.near = f.near;
        seen.near_depths = boxDepths(depth_mode, truth.near, f.near, radius, cam);
      }
    }
    previous_camera = wMc;
    if (!seen.far_found && !seen.near_found) ++sum.frames_without_detection;

    RobotFeedback fb;
    fb.arm = world.sensors().arm;
    fb.odometry = world.sensors().odometry;
    fb.gripper = world.sensors().gripper;
    fb.joint_fault = world.sensors().joint_fault;
    const Decision d = arbiter.tick(seen, fb, SafetyInputs{}, world.time(), dt);
    for (auto& e : arbiter.takeEvents()) result.events.push_back(e);

    TickRecord r = makeTickRecord(world.time(), i, seen, d, fb, &truth);
    r.base = world.truth().base;  // the simulator knows the true pose
    if (d.behavior == Behavior::ApproachFar || d.behavior == Behavior::ApproachNear)
      ever_approached = true;
    if (std::isfinite(r.error_norm1)) sum.final_error_px = r.error_norm1;
    if (d.behavior == Behavior::Grasp && std::isnan(sum.time_to_converge))
      sum.time_to_converge = r.time;
    result.ticks.push_back(r);

    if (d.outcome != Outcome::Running) {
      sum.outcome = outcomeName(d.outcome);
      if (d.outcome == Outcome::Reached) sum.time_to_converge = r.time;
      if (d.outcome == Outcome::Grasped) sum.time_to_grasp = r.time;
      break;
    }
    // Lost for good: idle for two seconds after having approached.
    if (d.behavior == Behavior::Idle && ever_approached) {
      if (idle_since < 0) idle_since = r.time;
      if (r.time - idle_since > 2.0) {
        sum.outcome = outcomeName(Outcome::TargetLost);
        break;
      }
    } else {
      idle_since = -1;
    }
    world.command(d.u);
    world.gripper(d.close_gripper);
    world.step(dt);
  }
  sum.converged = sum.outcome == "reached" || sum.outcome == "grasped";
  const TickRecord& last = result.ticks.back();
  sum.final_distance = last.target_distance;
  sum.duration = last.time;
  sum.ticks = long(result.ticks.size());
  measureOvershoot(result.ticks, sum);
  return result;
}

}  // namespace visgrasp
