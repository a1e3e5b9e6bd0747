#include "sim/sim_camera.h"

#include <opencv2/imgproc.hpp>

namespace visgrasp {

RobotFeedback WorldRobot::feedback() const {
  RobotFeedback fb;
  fb.arm = world_.sensors().arm;
  fb.odometry = world_.sensors().odometry;
  fb.gripper = world_.sensors().gripper;
  fb.joint_fault = world_.sensors().joint_fault;
  return fb;
}

void WorldRobot::send(const Command& u, bool close_gripper, unsigned /*seq*/) {
  if (latency_ <= 0) {
    world_.command(u);
    world_.gripper(close_gripper);
    return;
  }
  in_flight_.push_back({world_.time() + latency_, u, close_gripper});
}

void WorldRobot::stop() {
  in_flight_.clear();
  world_.command(Command::Zero());
}

void WorldRobot::advance(double dt) {
  const double end = world_.time() + dt;
  while (!in_flight_.empty() && in_flight_.front().arrives <= end + 1e-12) {
    const InFlight c = in_flight_.front();
    in_flight_.pop_front();
    if (c.arrives > world_.time()) world_.step(c.arrives - world_.time());
    world_.command(c.u);
    world_.gripper(c.close);
  }
  if (end > world_.time()) world_.step(end - world_.time());
}

namespace {
// The drop stream's seed: apart from the render noise's and the ideal camera's.
unsigned dropSeed(unsigned seed) { return seed * 2654435761u + 97u; }
bool dropped(double share, std::mt19937& rng) {
  return share > 0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < share;
}
}  // namespace

std::optional<CameraView> WorldPoses::view() const {
  return CameraView{world_.cameraPose(), world_.target(), world_.truth().base};
}

TruthCamera::TruthCamera(const Scenario& sc, const PoseProvider& poses)
    : poses_(poses),
      drop_(sc.params.get("world.frame_drop")),
      drop_rng_(dropSeed(sc.seed)),
      spec_(sc.world.target),
      camera_(sc.camera) {}

FrameProvider::Result TruthCamera::truthFrame(Frame& frame, CameraView& view) {
  const auto v = poses_.view();
  if (!v) return Result::Ended;
  if (dropped(drop_, drop_rng_)) return Result::Dropped;
  view = *v;
  frame.truth = targetTruth(spec_, view.target, view.wMc, camera_);
  frame.true_base = view.true_base;
  return Result::Frame;
}

FrameProvider::Result TruthCamera::next(Frame& frame) {
  CameraView view;
  return truthFrame(frame, view);
}

RenderedCamera::RenderedCamera(const Scenario& sc, const PoseProvider& poses)
    : TruthCamera(sc, poses), options_(RenderOptions::fromParams(sc.params)), rng_(sc.seed) {
  const TargetPlacement& p = sc.world.target_start;
  scene_ = makeRenderScene(sc.params, sc.world.target, p.center_w.x(), p.center_w.z(), p.yaw,
                           sc.support_y);
  const CameraModel& cam = camera();
  if (!sc.lens.none()) {
    lens_x_.create(cam.height, cam.width, CV_32FC1);
    lens_y_.create(cam.height, cam.width, CV_32FC1);
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        const cv::Point2d q = vision::undistortPoint(cam, sc.lens, cv::Point2d(u, v));
        lens_x_.at<float>(v, u) = float(q.x);
        lens_y_.at<float>(v, u) = float(q.y);
      }
  }
}

FrameProvider::Result RenderedCamera::next(Frame& frame) {
  CameraView view;
  const Result r = truthFrame(frame, view);
  if (r != Result::Frame) return r;
  scene_.placement = view.target;
  const bool blur = options_.blur_samples > 1 && previous_;
  renderer_.render(scene_, camera(), view.wMc, options_, rng_,
                   lens_x_.empty() ? frame.image : pinhole_, blur ? &*previous_ : nullptr);
  if (!lens_x_.empty())
    cv::remap(pinhole_, frame.image, lens_x_, lens_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  previous_ = view.wMc;
  return Result::Frame;
}

IdealPerceiver::IdealPerceiver(const Scenario& sc)
    : camera_(CameraModel::fromParams(sc.params)),
      reading_(sc),
      options_{sc.params.get("sim.ideal_noise_px"), sc.params.get("sim.ideal_dropout")},
      near_range_(sc.params.get("sim.ideal_near_range")),
      radius_(sc.target.radius()),
      id_(sc.target.id),
      depth_mode_(sc.params.getChoice("sim.depth")),
      rng_(sc.seed) {}

namespace {
// Depth of the two corners of a box as sim.depth says.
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

Perception IdealPerceiver::perceive(const Frame& frame, const RobotFeedback& /*robot*/) {
  Perception seen;
  if (!frame.truth) return seen;
  const TargetTruth& truth = *frame.truth;
  const IdealFeatures f = idealFeatures(truth, options_, rng_);
  seen.far_found = f.far_ok;
  seen.near_found = f.near_ok && truth.axis_distance <= near_range_;
  seen.id = id_;
  if (f.far_ok) {
    seen.far = reading_(f.far);
    seen.far_depths = boxDepths(depth_mode_, truth.far, seen.far, radius_, camera_);
  }
  if (seen.near_found) {
    seen.near = reading_(f.near);
    seen.near_depths = boxDepths(depth_mode_, truth.near, seen.near, radius_, camera_);
  }
  return seen;
}

SimRig makeSimRig(const Scenario& sc, const PoseProvider& poses, bool images) {
  SimRig rig;
  const bool rendered = sc.params.getChoice("sim.camera") == "rendered";
  if (rendered || images)
    rig.frames = std::make_unique<RenderedCamera>(sc, poses);
  else
    rig.frames = std::make_unique<TruthCamera>(sc, poses);
  if (rendered) {
    TargetFamily family;
    family.targets.push_back(sc.target);  // the detector knows the spec, not the true can
    rig.perceiver = std::make_unique<DetectorPerceiver>(sc.params, family);
  } else {
    rig.perceiver = std::make_unique<IdealPerceiver>(sc);
  }
  return rig;
}

DesiredFeatures scenarioDesired(const Scenario& sc) {
  DesiredFeatures d;
  if (sc.far.enabled) d.far = sc.far.features, d.far_tilt = sc.far.tilt;
  if (sc.near.enabled) d.near = sc.near.features, d.near_tilt = sc.near.tilt;
  return d;
}

}  // namespace visgrasp
