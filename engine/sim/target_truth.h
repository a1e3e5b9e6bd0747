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
#include "config/types.h"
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

// The ground-truth value types (TruthPoint, CornerSet, TargetTruth) are in config/types.h:
// behaviour reads a frame's truth without including the simulator.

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
