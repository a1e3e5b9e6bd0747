#include "sim/target_truth.h"

#include <cmath>

namespace visgrasp {

namespace {

bool finite(const Pose& p) {
  return p.R.allFinite() && p.t.allFinite();
}

bool validCamera(const CameraModel& c) {
  return std::isfinite(c.lx) && std::isfinite(c.ly) && std::isfinite(c.cx) && std::isfinite(c.cy) &&
         c.lx > 0 && c.ly > 0 && c.width > 0 && c.height > 0;
}

TruthPoint makePoint(const TargetSpec& spec, const TargetPlacement& place, const Pose& cMw,
                     const CameraModel& cam, double h, double phi, bool unoccluded) {
  TruthPoint p;
  p.phi = phi;
  p.p_w = targetSurfacePoint(spec, place, h, phi);
  const Eigen::Vector3d pc = cMw * p.p_w;
  p.depth = pc.z();
  p.in_front = pc.z() > kMinDepth;
  if (p.in_front) {
    p.px = {cam.cx + cam.lx * pc.x() / pc.z(), cam.cy + cam.ly * pc.y() / pc.z()};
    p.in_image = p.px.x() >= -0.5 && p.px.x() <= cam.width - 0.5 && p.px.y() >= -0.5 &&
                 p.px.y() <= cam.height - 0.5;
  }
  p.unoccluded = unoccluded;
  return p;
}

}  // namespace

TargetPlacement placeOnSupport(const TargetSpec& spec, double x, double z, double support_y,
                               double yaw) {
  TargetPlacement p;
  p.center_w = {x, support_y - spec.can_height + spec.referenceBelowCanTop(), z};
  p.yaw = yaw;
  return p;
}

Eigen::Matrix3d targetRotation(const TargetPlacement& place) {
  const double s = std::sin(place.yaw), c = std::cos(place.yaw);
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Eigen::Vector3d targetSurfacePoint(const TargetSpec& spec, const TargetPlacement& place, double h,
                                   double phi) {
  const double r = spec.radius();
  const Eigen::Vector3d p_t(r * std::sin(phi), h - 0.5 * spec.patternHeight(), -r * std::cos(phi));
  return place.center_w + targetRotation(place) * p_t;
}

TargetTruth targetTruth(const TargetSpec& spec, const TargetPlacement& place, const Pose& wMc,
                        const CameraModel& cam) {
  TargetTruth t;
  if (!finite(wMc) || !place.center_w.allFinite() || !std::isfinite(place.yaw) ||
      !validCamera(cam) || !(spec.diameter > 0) || !std::isfinite(spec.patternHeight()))
    return t;
  const Pose cMw = wMc.inverse();
  const Eigen::Vector3d o_t = targetRotation(place).transpose() * (wMc.t - place.center_w);
  const double r = spec.radius();
  t.axis_distance = std::hypot(o_t.x(), o_t.z());
  t.distance = (wMc.t - place.center_w).norm();
  t.center_depth = (cMw * place.center_w).z();
  // Plan view: the camera faces the surface normal at phi_c; the two tangent points are at
  // phi_c -+ alpha, cos(alpha) = R / D (increasing phi runs to the viewer's right).
  const bool outside = t.axis_distance > r * (1 + 1e-9);
  const double phi_c = std::atan2(o_t.x(), -o_t.z());
  const double alpha = outside ? std::acos(r / t.axis_distance) : 0.0;
  const double left = phi_c - alpha, right = phi_c + alpha;
  auto corners = [&](double h_top, double h_bottom) {
    CornerSet c;
    c.tl = makePoint(spec, place, cMw, cam, h_top, left, outside);
    c.tr = makePoint(spec, place, cMw, cam, h_top, right, outside);
    c.bl = makePoint(spec, place, cMw, cam, h_bottom, left, outside);
    c.br = makePoint(spec, place, cMw, cam, h_bottom, right, outside);
    return c;
  };
  t.far = corners(0.0, spec.patternHeight());
  t.near = corners(spec.bandTop(2), spec.bandBottom(2));
  t.valid = outside;
  return t;
}

IdealFeatures idealFeatures(const TargetTruth& truth, const IdealOptions& opt, std::mt19937& rng) {
  IdealFeatures f;
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double sigma = std::isfinite(opt.sigma_px) && opt.sigma_px > 0 ? opt.sigma_px : 0.0;
  auto one = [&](const CornerSet& c, Eigen::Vector4d& out, Eigen::Vector2d& depths) {
    Eigen::Vector4d n;
    for (int i = 0; i < 4; ++i) n[i] = noise(rng);
    const bool dropped = uniform(rng) < opt.dropout;
    out = c.tlbr() + sigma * n;
    depths = c.depths();
    return truth.valid && c.allVisible() && !dropped;
  };
  f.far_ok = one(truth.far, f.far, f.far_depths);
  f.near_ok = one(truth.near, f.near, f.near_depths);
  return f;
}

}  // namespace visgrasp
