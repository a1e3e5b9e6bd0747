#pragma once
// Rendered test frames for the detector: the simulator's ray-cast camera (sim/render.h) with
// exact ground truth (sim/target_truth.h), the target placed anywhere in view.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "config/models.h"
#include "config/params.h"
#include "sim/render.h"
#include "sim/target_truth.h"
#include "vision/target_spec.h"

namespace visgrasp::test {

struct Shot {
  cv::Mat image;
  TargetTruth truth;
  double distance = 0;  // camera centre to the target axis in plan view, m
  RenderStatus status = RenderStatus::Ok;
};

// One view: camera at the world origin pitched by `pitch` (rad, positive looks up); target axis
// at plan distance d, seen at horizontal angle az (rad, positive right), pattern centre at
// height dy in {W} (y down), turned by yaw. Light and noise from the params.
// `table`: the can stands on a table (whose front edge hides the can's bottom when the camera is
// below the table top); otherwise the can stands on nothing (so it can be anywhere in view).
inline Shot renderShot(const ParamSet& params, const TargetSpec& spec, double d, double az,
                       double dy, double yaw, double pitch, std::mt19937& rng, bool table = false) {
  static thread_local Renderer renderer;
  const CameraModel cam = CameraModel::fromParams(params);
  Pose wMc;
  wMc.R = Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const double x = d * std::sin(az), z = d * std::cos(az);
  const double support_y = dy + spec.can_height - spec.referenceBelowCanTop();
  RenderScene scene = makeRenderScene(params, spec, x, z, yaw, support_y);
  if (!table) scene.boxes.clear();
  // A can seen below the floor (low in a far view) stands on the floor lowered to it.
  scene.floor_y = std::max(scene.floor_y, scene.support_y);
  Shot s;
  s.distance = d;
  s.status = renderer.render(scene, cam, wMc, RenderOptions::fromParams(params), rng, s.image);
  s.truth = targetTruth(spec, scene.placement, wMc, cam);
  return s;
}

// A random view at plan distance d with the whole box (far, or near = V3) inside the image with
// `margin` px to spare, seen from a random side, camera pitch within +-max_pitch.
inline Shot randomShot(const ParamSet& params, const TargetSpec& spec, double d, bool near,
                       std::mt19937& rng, double max_pitch = 0.08, int margin = 4) {
  const CameraModel cam = CameraModel::fromParams(params);
  std::uniform_real_distribution<double> U(0, 1);
  const double pitch = (2 * U(rng) - 1) * max_pitch;
  const double R = spec.radius();
  const double half_w = std::asin(std::min(0.99, R / d));  // angular half width
  const double half_h_box = 0.5 * (near ? spec.bands[2] : spec.patternHeight());
  const double zt = (d * d - R * R) / d;
  const double half_h = std::atan(half_h_box / zt);
  const double fov_x = std::atan((cam.width / 2.0 - margin) / cam.lx);
  const double fov_y = std::atan((cam.height / 2.0 - margin) / cam.ly);
  const double ax = std::max(0.0, fov_x - half_w - 0.02), ay = std::max(0.0, fov_y - half_h - 0.02);
  // Redrawn until the four corners are `margin` px inside (the angles above are approximate).
  for (int attempt = 0;; ++attempt) {
    const double az = (2 * U(rng) - 1) * ax;
    const double el = (2 * U(rng) - 1) * ay + pitch;  // elevation of the centre (positive up)
    const double dy = -std::tan(el) * d;
    const double yaw = 2 * std::numbers::pi * U(rng);
    Shot s = renderShot(params, spec, d, az, dy, yaw, pitch, rng);
    const CornerSet& c = near ? s.truth.near : s.truth.far;
    bool inside = true;
    for (const TruthPoint* p : {&c.tl, &c.tr, &c.bl, &c.br})
      inside &= p->px.x() >= margin - 0.5 && p->px.x() <= cam.width - 0.5 - margin &&
                p->px.y() >= margin - 0.5 && p->px.y() <= cam.height - 0.5 - margin;
    if (inside || attempt >= 20) return s;
  }
}

}  // namespace visgrasp::test
