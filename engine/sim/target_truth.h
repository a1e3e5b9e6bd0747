#pragma once
// Ground truth of the simulated camera: exact image features of the target (docs/rendering.md).
//
// The target is the upright cylinder of vision/target_spec.h, its frame {T} placed in {W} by a
// TargetPlacement. A far corner (thesis 3.2: top-left and bottom-right of the whole pattern) is
// where a silhouette line of the cylinder meets the image of the pattern's top (or bottom) circle.
// On a vertical cylinder the silhouette (contour generator) is the pair of vertical lines whose
// points P satisfy n(P).(P - o) = 0, o the camera centre: in plan view, the tangent points from o
// to the circle of radius R, at angles phi_c -+ acos(R / D) (D = plan distance from o to the axis,
// phi_c = the angle facing the camera). The image of the circle touches the silhouette line there,
// so that point IS the image-space corner. Near corners are the same construction at the top and
// bottom of V3. Left/right are as seen by an upright viewer (no camera roll: image left/right);
// top/bottom are world heights (pattern top = h 0, bottom = h patternHeight()).
#include <Eigen/Core>
#include <random>

#include "config/models.h"
#include "control/kinematics.h"
#include "vision/target_spec.h"

namespace visgrasp {

// Where the target stands: reference point (on the axis at the pattern's vertical centre) in {W},
// and its rotation about the vertical axis (the same sense as BasePose::heading: z_T -> x_W).
struct TargetPlacement {
  Eigen::Vector3d center_w = Eigen::Vector3d::Zero();
  double yaw = 0.0;  // rad
  bool operator==(const TargetPlacement&) const = default;
};

// The placement of a can standing on a support whose top is at height y = support_y in {W}.
TargetPlacement placeOnSupport(const TargetSpec& spec, double x, double z, double support_y,
                               double yaw = 0.0);
// Rotation {T} -> {W} of a placement, and the world point of the surface at (h, phi) (see
// target_spec.h: h metres down from the top of V1, phi the angle around the axis).
Eigen::Matrix3d targetRotation(const TargetPlacement& place);
Eigen::Vector3d targetSurfacePoint(const TargetSpec& spec, const TargetPlacement& place, double h,
                                   double phi);

// One ground-truth image point.
struct TruthPoint {
  Eigen::Vector2d px = Eigen::Vector2d::Zero();   // pixel, origin at the top-left pixel's centre
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero();  // the 3-D point in {W}
  double phi = 0.0;                               // its angle on the cylinder (rad)
  double depth = 0.0;                             // z in {C}, m
  bool in_front = false;                          // depth > kMinDepth
  bool in_image = false;    // px inside [-0.5, width - 0.5] x [-0.5, height - 0.5]
  bool unoccluded = false;  // not hidden by the target itself (false: no silhouette exists)
  bool visible() const { return in_front && in_image && unoccluded; }
};

// The four corners of a box on the cylinder (the whole pattern, or the bar V3).
struct CornerSet {
  TruthPoint tl, tr, bl, br;
  bool allVisible() const { return tl.visible() && tr.visible() && bl.visible() && br.visible(); }
  // The thesis's two-point feature [u_tl v_tl u_br v_br] (pixels, origin top-left) and depths.
  Eigen::Vector4d tlbr() const { return {tl.px.x(), tl.px.y(), br.px.x(), br.px.y()}; }
  Eigen::Vector2d depths() const { return {tl.depth, br.depth}; }
};

// Ground truth for one camera pose.
struct TargetTruth {
  bool valid = false;          // inputs finite and the camera outside the cylinder (in plan view)
  CornerSet far;               // pattern box: top of V1 and bottom of V5
  CornerSet near;              // bar V3: its top and bottom
  double distance = 0.0;       // camera centre to the reference point, m
  double axis_distance = 0.0;  // camera centre to the axis in plan view (D), m
  double center_depth = 0.0;   // z of the reference point in {C}, m
};

constexpr double kMinDepth = 1e-3;  // m: points nearer the camera plane count as behind it

// Exact ground truth; never throws (NaN or degenerate inputs give valid = false, all points not
// visible).
TargetTruth targetTruth(const TargetSpec& spec, const TargetPlacement& place, const Pose& wMc,
                        const CameraModel& cam);

// "Ideal" detector output: the ground truth with Gaussian pixel noise and random dropouts.
struct IdealOptions {
  double sigma_px = 0.0;  // standard deviation added to every coordinate, px
  double dropout = 0.0;   // probability that a feature set is reported missing, 0..1
};
struct IdealFeatures {
  bool far_ok = false, near_ok = false;  // detected: all four corners visible and not dropped
  Eigen::Vector4d far = Eigen::Vector4d::Zero();   // [u_tl v_tl u_br v_br], origin top-left
  Eigen::Vector4d near = Eigen::Vector4d::Zero();  // same for V3
  Eigen::Vector2d far_depths = Eigen::Vector2d::Zero(), near_depths = Eigen::Vector2d::Zero();
};
// Draws from rng in a fixed order (far noise, far dropout, near noise, near dropout) whatever is
// visible, so a seed gives the same sequence in every run.
IdealFeatures idealFeatures(const TargetTruth& truth, const IdealOptions& opt, std::mt19937& rng);

}  // namespace visgrasp
