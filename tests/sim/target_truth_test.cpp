// Ground-truth features against independent brute-force geometry (sampled circles, own pinhole).
#include "sim/target_truth.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

namespace visgrasp {
namespace {

constexpr double kPi = std::numbers::pi;

// A camera at eye_w looking at target_w, then pitched (about its x) and yawed (about its y).
Pose lookAt(const Eigen::Vector3d& eye_w, const Eigen::Vector3d& target_w, double pitch = 0,
            double roll = 0) {
  const Eigen::Vector3d f = (target_w - eye_w).normalized();
  const Eigen::Vector3d down(0, 1, 0);
  const Eigen::Vector3d x = down.cross(f).normalized();  // right
  const Eigen::Vector3d y = f.cross(x);                  // down
  Pose p;
  p.R.col(0) = x;
  p.R.col(1) = y;
  p.R.col(2) = f;
  p.R = p.R * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()).toRotationMatrix() *
        Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.t = eye_w;
  return p;
}

// The surface point written out from target_spec.h's formula, independently of the code.
Eigen::Vector3d surface(const TargetSpec& s, const TargetPlacement& pl, double h, double phi) {
  const double r = 0.5 * s.diameter;
  const Eigen::Vector3d p_t(r * std::sin(phi), h - 0.5 * s.patternHeight(), -r * std::cos(phi));
  return pl.center_w + Eigen::AngleAxisd(pl.yaw, Eigen::Vector3d::UnitY()) * p_t;
}

Eigen::Vector3d toCamera(const Pose& wMc, const Eigen::Vector3d& p_w) {
  return wMc.R.transpose() * (p_w - wMc.t);
}

Eigen::Vector2d pixel(const CameraModel& cam, const Pose& wMc, const Eigen::Vector3d& p_w) {
  const Eigen::Vector3d p = toCamera(wMc, p_w);
  return {cam.cx + cam.lx * p.x() / p.z(), cam.cy + cam.ly * p.y() / p.z()};
}

struct View {
  TargetPlacement place;
  Pose wMc;
};

// Random views of the target from 0.2 to 3 m, all around it, at assorted heights and pitches.
std::vector<View> randomViews(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<View> views;
  for (int k = 0; k < n; ++k) {
    View v;
    v.place.center_w = {U(rng) - 0.5, 0.3 * (U(rng) - 0.5), 1 + U(rng)};
    v.place.yaw = 2 * kPi * U(rng);
    const double az = 2 * kPi * U(rng), dist = 0.2 + 2.8 * U(rng);
    const Eigen::Vector3d eye =
        v.place.center_w +
        Eigen::Vector3d(dist * std::sin(az), 0.4 * (U(rng) - 0.5), -dist * std::cos(az));
    v.wMc = lookAt(eye, v.place.center_w, 0.3 * (U(rng) - 0.5), 0.1 * (U(rng) - 0.5));
    views.push_back(v);
  }
  return views;
}

TEST(TargetTruth, TangentPointsAreTheExtremeViewingAnglesOfTheCircle) {
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  for (const View& v : randomViews(15, 1)) {
    const TargetTruth t = targetTruth(spec, v.place, v.wMc, cam);
    ASSERT_TRUE(t.valid);
    for (double h : {0.0, spec.patternHeight(), spec.bandTop(2), spec.bandBottom(2)}) {
      // Brute force: the plan-view angle, seen from the camera centre, of each circle point
      // relative to the axis; its extremes are the silhouette points.
      const Eigen::Vector3d o = v.wMc.t, c = v.place.center_w;
      const Eigen::Vector2d axis(c.x() - o.x(), c.z() - o.z());
      double lo = 1e9, hi = -1e9;
      Eigen::Vector3d p_lo = Eigen::Vector3d::Zero(), p_hi = p_lo;
      const int N = 50000;
      for (int k = 0; k < N; ++k) {
        const Eigen::Vector3d p = surface(spec, v.place, h, 2 * kPi * k / N);
        const Eigen::Vector2d q(p.x() - o.x(), p.z() - o.z());
        // Positive: to the right of the axis for an upright viewer (+x is right when facing +z).
        const double a = std::atan2(q.x() * axis.y() - q.y() * axis.x(), axis.dot(q));
        if (a < lo) lo = a, p_lo = p;
        if (a > hi) hi = a, p_hi = p;
      }
      const CornerSet& set = h == 0.0 || h == spec.patternHeight() ? t.far : t.near;
      const bool top = h == 0.0 || h == spec.bandTop(2);
      const Eigen::Vector3d& left = top ? set.tl.p_w : set.bl.p_w;
      const Eigen::Vector3d& right = top ? set.tr.p_w : set.br.p_w;
      // Step 2 pi R / N = 4.4e-6 m; the brute-force argmax is within a step or two.
      EXPECT_LT((left - p_lo).norm(), 1e-5) << "h " << h;
      EXPECT_LT((right - p_hi).norm(), 1e-5) << "h " << h;
    }
  }
}

TEST(TargetTruth, LevelCameraCornersAreTheExtremeImageColumnsOfTheCircle) {
  // Level camera (no pitch, no roll): vertical lines stay vertical in the image, so the corners
  // are where the projected top and bottom circles reach their extreme u.
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(0, 1);
  for (int k = 0; k < 15; ++k) {
    TargetPlacement place{{0.3 * (U(rng) - 0.5), 0.1, 1.0}, 2 * kPi * U(rng)};
    const Eigen::Vector3d eye(0.4 * (U(rng) - 0.5), 0.1 + 0.3 * (U(rng) - 0.5),
                              1.0 - 0.25 - 1.5 * U(rng));
    Pose wMc;  // facing +z, then turned about the vertical only
    wMc.R = Eigen::AngleAxisd(0.3 * (U(rng) - 0.5), Eigen::Vector3d::UnitY()).toRotationMatrix();
    wMc.t = eye;
    const TargetTruth t = targetTruth(spec, place, wMc, cam);
    ASSERT_TRUE(t.valid);
    for (double h : {0.0, spec.patternHeight()}) {
      double umin = 1e9, umax = -1e9;
      Eigen::Vector2d pmin = Eigen::Vector2d::Zero(), pmax = pmin;
      const int N = 100000;
      for (int i = 0; i < N; ++i) {
        const Eigen::Vector2d px = pixel(cam, wMc, surface(spec, place, h, 2 * kPi * i / N));
        if (px.x() < umin) umin = px.x(), pmin = px;
        if (px.x() > umax) umax = px.x(), pmax = px;
      }
      const TruthPoint& l = h == 0.0 ? t.far.tl : t.far.bl;
      const TruthPoint& r = h == 0.0 ? t.far.tr : t.far.br;
      EXPECT_NEAR(l.px.x(), pmin.x(), 1e-6);
      EXPECT_NEAR(l.px.y(), pmin.y(), 0.01);
      EXPECT_NEAR(r.px.x(), pmax.x(), 1e-6);
      EXPECT_NEAR(r.px.y(), pmax.y(), 0.01);
    }
  }
}

// Signed distance of q from the image line through a and b (positive to the right of a->b).
double sideOf(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = (b - a).normalized();
  return d.x() * (q.y() - a.y()) - d.y() * (q.x() - a.x());
}

TEST(TargetTruth, SilhouetteLineTouchesTheImageOfTheCircleAtTheCorner) {
  // Any camera (pitched, slightly rolled): the image line through the left corners is tangent to
  // the images of the top and bottom circles: the whole circle lies on one side, touching at tl.
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  for (const View& v : randomViews(15, 3)) {
    const TargetTruth t = targetTruth(spec, v.place, v.wMc, cam);
    ASSERT_TRUE(t.valid);
    struct Corner {
      const TruthPoint& corner;
      double h;
    };
    struct Side {
      const TruthPoint &top, &bottom;
    };
    for (const Side& side : {Side{t.far.tl, t.far.bl}, Side{t.far.tr, t.far.br}}) {
      for (const Corner& c : {Corner{side.top, 0.0}, Corner{side.bottom, spec.patternHeight()}}) {
        std::vector<std::pair<double, double>> d;  // (phi, signed distance)
        const int N = 40000;
        for (int i = 0; i < N; ++i) {
          const double phi = 2 * kPi * i / N;
          const Eigen::Vector3d p = surface(spec, v.place, c.h, phi);
          if (toCamera(v.wMc, p).z() <= 0) continue;
          d.emplace_back(phi, sideOf(side.top.px, side.bottom.px, pixel(cam, v.wMc, p)));
        }
        double far = 0;
        for (const auto& [phi, dist] : d)
          if (std::abs(dist) > std::abs(far)) far = dist;
        const double sign = far > 0 ? 1 : -1;
        double closest = 1e9, phi_closest = 0;
        for (const auto& [phi, dist] : d) {
          EXPECT_GT(sign * dist, -1e-6) << "circle crosses the silhouette line";
          if (sign * dist < closest) closest = sign * dist, phi_closest = phi;
        }
        // Touching, at the corner's angle.
        EXPECT_LT(closest, 1e-6);
        EXPECT_NEAR(std::remainder(phi_closest - c.corner.phi, 2 * kPi), 0.0, 5e-4);
      }
    }
  }
}

TEST(TargetTruth, PointsDepthsAndDistanceFollowThePinholeModel) {
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  for (const View& v : randomViews(20, 4)) {
    const TargetTruth t = targetTruth(spec, v.place, v.wMc, cam);
    for (const TruthPoint* p :
         {&t.far.tl, &t.far.tr, &t.far.bl, &t.far.br, &t.near.tl, &t.near.br}) {
      EXPECT_NEAR(p->depth, toCamera(v.wMc, p->p_w).z(), 1e-12);
      EXPECT_LT((p->px - pixel(cam, v.wMc, p->p_w)).norm(), 1e-9);
      // On the cylinder, at a pattern height.
      const Eigen::Vector3d rel = p->p_w - v.place.center_w;
      EXPECT_NEAR(std::hypot(rel.x(), rel.z()), spec.radius(), 1e-12);
    }
    EXPECT_NEAR(t.far.tl.p_w.y() - v.place.center_w.y(), -0.5 * spec.patternHeight(), 1e-12);
    EXPECT_NEAR(t.far.br.p_w.y() - v.place.center_w.y(), 0.5 * spec.patternHeight(), 1e-12);
    EXPECT_NEAR(t.near.tl.p_w.y() - t.far.tl.p_w.y(), spec.bandTop(2), 1e-12);
    EXPECT_NEAR(t.near.br.p_w.y() - t.far.tl.p_w.y(), spec.bandBottom(2), 1e-12);
    // Near corners lie on the same silhouette generators as the far ones.
    EXPECT_NEAR(t.near.tl.phi, t.far.tl.phi, 1e-12);
    EXPECT_NEAR(t.near.br.phi, t.far.br.phi, 1e-12);
    EXPECT_NEAR(t.distance, (v.wMc.t - v.place.center_w).norm(), 1e-12);
    EXPECT_NEAR(t.center_depth, toCamera(v.wMc, v.place.center_w).z(), 1e-12);
  }
}

TEST(TargetTruth, SameImageFromEverySideAndAnyYaw) {
  // The cylinder looks the same from every side: turn the camera around the axis (and the target
  // about itself) and the corners stay put; the angles follow the yaw.
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const TargetPlacement base{{0.05, 0.02, 1.2}, 0.0};
  const Eigen::Vector3d offset(0.03, -0.08, -0.6);  // camera relative to the target, at azimuth 0
  const Pose wMc0 = lookAt(base.center_w + offset, base.center_w + Eigen::Vector3d(0.02, 0, 0));
  const TargetTruth t0 = targetTruth(spec, base, wMc0, cam);
  ASSERT_TRUE(t0.far.allVisible());
  for (int k = 0; k < 12; ++k) {
    const double az = 2 * kPi * k / 12;
    const Eigen::Matrix3d Ry = Eigen::AngleAxisd(az, Eigen::Vector3d::UnitY()).toRotationMatrix();
    Pose wMc;
    wMc.R = Ry * wMc0.R;
    wMc.t = base.center_w + Ry * (wMc0.t - base.center_w);
    for (double yaw : {0.0, 1.0, -2.5}) {
      const TargetTruth t = targetTruth(spec, {base.center_w, yaw}, wMc, cam);
      ASSERT_TRUE(t.far.allVisible()) << "azimuth " << az;
      EXPECT_LT((t.far.tlbr() - t0.far.tlbr()).norm(), 1e-9);
      EXPECT_LT((t.near.tlbr() - t0.near.tlbr()).norm(), 1e-9);
      // Turning by az about y maps the plan angle phi to phi - az; the yaw adds to it.
      EXPECT_NEAR(std::remainder(t.far.tl.phi - (t0.far.tl.phi - az + yaw), 2 * kPi), 0, 1e-9);
      EXPECT_LT(t.far.tl.px.x(), t.far.tr.px.x());
      EXPECT_LT(t.far.tl.px.y(), t.far.bl.px.y());
    }
  }
}

TEST(TargetTruth, OutOfViewAndBehindTheCamera) {
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const TargetPlacement place{{0, 0, 1}, 0};
  // Behind: the camera looks away.
  Pose away = lookAt({0, 0, 0}, {0, 0, -1});
  TargetTruth t = targetTruth(spec, place, away, cam);
  EXPECT_TRUE(t.valid);
  EXPECT_FALSE(t.far.tl.in_front);
  EXPECT_FALSE(t.far.tl.visible());
  EXPECT_FALSE(t.far.allVisible());
  EXPECT_LT(t.far.tl.depth, 0);
  // Out of view: turned 60 degrees away (the half field of view is about 29 degrees).
  Pose aside = lookAt({0, 0, 0}, {std::tan(60 * kPi / 180), 0, 1});
  t = targetTruth(spec, place, aside, cam);
  EXPECT_TRUE(t.far.tl.in_front);
  EXPECT_FALSE(t.far.tl.in_image);
  EXPECT_FALSE(t.far.allVisible());
  // Partly out of view: so close that the pattern is taller than the image.
  Pose close = lookAt({0, 0, 1 - 0.06}, {0, 0, 1});
  t = targetTruth(spec, place, close, cam);
  EXPECT_TRUE(t.valid);
  EXPECT_FALSE(t.far.tl.in_image);
  EXPECT_TRUE(t.near.allVisible() || !t.near.tl.in_image);
  // In plain view.
  t = targetTruth(spec, place, lookAt({0, 0, 0.2}, {0, 0, 1}), cam);
  EXPECT_TRUE(t.far.allVisible());
  EXPECT_TRUE(t.near.allVisible());
}

TEST(TargetTruth, CameraInsideTheCylinderOrBadInputsGiveNoFeatures) {
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const TargetPlacement place{{0, 0, 1}, 0};
  // Above the can, inside its radius: no silhouette.
  TargetTruth t = targetTruth(spec, place, lookAt({0.01, -0.5, 1.0}, {0.0, 0.0, 1.01}), cam);
  EXPECT_FALSE(t.valid);
  EXPECT_FALSE(t.far.tl.unoccluded);
  EXPECT_FALSE(t.far.allVisible());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Pose bad = lookAt({0, 0, 0}, {0, 0, 1});
  bad.t.x() = nan;
  EXPECT_FALSE(targetTruth(spec, place, bad, cam).valid);
  bad = lookAt({0, 0, 0}, {0, 0, 1});
  bad.R(1, 1) = nan;
  EXPECT_FALSE(targetTruth(spec, place, bad, cam).far.tl.visible());
  EXPECT_FALSE(targetTruth(spec, {{nan, 0, 1}, 0}, lookAt({0, 0, 0}, {0, 0, 1}), cam).valid);
  EXPECT_FALSE(targetTruth(spec, {{0, 0, 1}, nan}, lookAt({0, 0, 0}, {0, 0, 1}), cam).valid);
  CameraModel bad_cam;
  bad_cam.lx = 0;
  EXPECT_FALSE(targetTruth(spec, place, lookAt({0, 0, 0}, {0, 0, 1}), bad_cam).valid);
}

TEST(TargetTruth, PlaceOnSupportPutsTheCanBottomOnTheSupport) {
  const TargetSpec spec = defaultTargetSpec();
  const TargetPlacement p = placeOnSupport(spec, 0.2, 1.5, 0.45, 0.7);
  // Can top = reference - (pattern_top + H/2); bottom = top + can height.
  const double top = p.center_w.y() - spec.pattern_top - 0.5 * spec.patternHeight();
  EXPECT_NEAR(top + spec.can_height, 0.45, 1e-12);
  EXPECT_EQ(p.center_w.x(), 0.2);
  EXPECT_EQ(p.center_w.z(), 1.5);
  EXPECT_EQ(p.yaw, 0.7);
}

TEST(IdealFeatures, NoiseDropoutsAndDeterminism) {
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const TargetTruth t = targetTruth(spec, {{0, 0, 1}, 0}, lookAt({0, 0, 0.2}, {0, 0, 1}), cam);
  ASSERT_TRUE(t.far.allVisible() && t.near.allVisible());
  std::mt19937 rng(7);
  // Exact without noise.
  IdealFeatures f = idealFeatures(t, {0.0, 0.0}, rng);
  EXPECT_TRUE(f.far_ok && f.near_ok);
  EXPECT_EQ(f.far, t.far.tlbr());
  EXPECT_EQ(f.near_depths, t.near.depths());
  // Noise and dropout statistics.
  const IdealOptions opt{0.5, 0.3};
  double sum = 0, sum2 = 0;
  int n = 0, dropped = 0;
  for (int k = 0; k < 4000; ++k) {
    f = idealFeatures(t, opt, rng);
    dropped += !f.far_ok;
    for (int i = 0; i < 4; ++i) {
      const double e = f.far[i] - t.far.tlbr()[i];
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.5, 0.02);
  EXPECT_NEAR(dropped / 4000.0, 0.3, 0.03);
  // A seed fixes the sequence.
  std::mt19937 a(11), b(11);
  for (int k = 0; k < 10; ++k) {
    const IdealFeatures fa = idealFeatures(t, opt, a), fb = idealFeatures(t, opt, b);
    EXPECT_EQ(fa.far, fb.far);
    EXPECT_EQ(fa.far_ok, fb.far_ok);
    EXPECT_EQ(fa.near, fb.near);
  }
  // Not visible: never reported, whatever the noise.
  const TargetTruth behind = targetTruth(spec, {{0, 0, 1}, 0}, lookAt({0, 0, 0}, {0, 0, -1}), cam);
  EXPECT_FALSE(idealFeatures(behind, {}, rng).far_ok);
  EXPECT_FALSE(idealFeatures(behind, {}, rng).near_ok);
}

}  // namespace
}  // namespace visgrasp
