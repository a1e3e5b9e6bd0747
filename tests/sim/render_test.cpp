// The ray-cast camera: edges measured in the rendered image (sub-pixel, from pixel coverage)
// against the ground truth; image content against rays intersected here; noise, blur, bad input.
#include "sim/render.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <random>

#include "sim/target_truth.h"

namespace visgrasp {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A camera at eye_w looking at target_w (no roll), then pitched about its x axis.
Pose lookAt(const Eigen::Vector3d& eye_w, const Eigen::Vector3d& target_w, double pitch = 0) {
  const Eigen::Vector3d f = (target_w - eye_w).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d(0, 1, 0).cross(f).normalized();
  Pose p;
  p.R.col(0) = x;
  p.R.col(1) = f.cross(x);
  p.R.col(2) = f;
  p.R = p.R * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.t = eye_w;
  return p;
}

// Level camera at eye_w turned about the vertical by `turn` (facing +z when 0).
Pose level(const Eigen::Vector3d& eye_w, double turn = 0) {
  Pose p;
  p.R = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.t = eye_w;
  return p;
}

constexpr double kFloorY = 0.45;

// Uniform floor and wall, flat light (radiance = albedo): edges between known plateaus.
RenderScene flatScene(const TargetPlacement& place) {
  RenderScene sc;
  sc.target = defaultTargetSpec();
  sc.placement = place;
  sc.floor_y = sc.support_y = kFloorY;
  sc.floor = {0.3, 0.0, 0.3};
  sc.wall = wallBehind(place, Eigen::Vector3d::Zero(), 1.0, {0.6, 0.0, 0.5});
  sc.light.ambient = 1.0;
  sc.light.diffuse = 0.0;
  return sc;
}

RenderOptions noiseless() {
  RenderOptions o;
  o.noise_sigma = 0;
  return o;
}

Eigen::Vector2d project(const CameraModel& cam, const Pose& wMc, const Eigen::Vector3d& p_w) {
  const Eigen::Vector3d p = wMc.R.transpose() * (p_w - wMc.t);
  return {cam.cx + cam.lx * p.x() / p.z(), cam.cy + cam.ly * p.y() / p.z()};
}

// Sub-pixel step position along a row (horizontal = true) or a column, from the pixel
// coverage: the window [a, b] must start and end on flat plateaus; NaN when they are not flat.
// Pixel k covers [k - 0.5, k + 0.5], so the step sits at a - 0.5 + sum of the first-plateau
// fractions.
double stepAt(const cv::Mat& img, int line, int a, int b, bool horizontal, int max_mixed = 2) {
  auto at = [&](int k) {
    return double(horizontal ? img.at<float>(line, k) : img.at<float>(k, line));
  };
  const int n = horizontal ? img.cols : img.rows;
  if (a < 0 || b >= n || b - a < 4) return kNaN;
  const double first = at(a), last = at(b);
  if (std::abs(at(a + 1) - first) > 1e-3 || std::abs(at(b - 1) - last) > 1e-3 ||
      std::abs(first - last) < 20)
    return kNaN;
  // One clean step: first plateau, at most max_mixed mixed pixels, last plateau, in that order.
  double sum = 0;
  int phase = 0, mixed = 0;
  for (int k = a; k <= b; ++k) {
    const double v = at(k);
    if (std::abs(v - first) <= 1e-3) {
      if (phase != 0) return kNaN;
    } else if (std::abs(v - last) <= 1e-3) {
      phase = 2;
    } else {
      if (phase == 2 || (v - last) * (first - v) < 0) return kNaN;  // outside the plateaus
      phase = 1;
      ++mixed;
    }
    sum += (v - last) / (first - last);
  }
  if (mixed > max_mixed) return kNaN;
  return a - 0.5 + sum;
}

// Least-squares line u = p + q v through (u, v) pairs.
struct Line {
  double p = 0, q = 0;
  double u(double v) const { return p + q * v; }
  // Perpendicular distance of an image point from the line.
  double distance(const Eigen::Vector2d& x) const {
    return std::abs(x.x() - u(x.y())) / std::sqrt(1 + q * q);
  }
};
Line fitLine(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::MatrixXd A(pts.size(), 2);
  Eigen::VectorXd b(pts.size());
  for (size_t k = 0; k < pts.size(); ++k) {
    A(k, 0) = 1;
    A(k, 1) = pts[k].y();
    b(k) = pts[k].x();
  }
  const Eigen::Vector2d x = A.colPivHouseholderQr().solve(b);
  return {x[0], x[1]};
}

// Measures one silhouette (left or right) from rows inside the uniform bands V1, V2, V4, V5.
std::vector<Eigen::Vector2d> silhouettePoints(const cv::Mat& img, const TargetSpec& spec,
                                              const TargetPlacement& place, const Pose& wMc,
                                              const CameraModel& cam, double phi) {
  std::vector<Eigen::Vector2d> pts;
  for (int band : {0, 1, 3, 4}) {
    const Eigen::Vector2d top =
        project(cam, wMc, targetSurfacePoint(spec, place, spec.bandTop(band), phi));
    const Eigen::Vector2d bot =
        project(cam, wMc, targetSurfacePoint(spec, place, spec.bandBottom(band), phi));
    for (int r = int(std::ceil(top.y() + 2)); r <= int(std::floor(bot.y() - 2)); ++r) {
      if (r < 0 || r >= img.rows) continue;
      const double s = (r - top.y()) / (bot.y() - top.y());
      const int guess = int(std::lround(top.x() + s * (bot.x() - top.x())));
      const double e = stepAt(img, r, guess - 4, guess + 4, true);
      if (std::isfinite(e)) pts.emplace_back(e, r);
    }
  }
  return pts;
}

// The v of the projected circle at height h on its front arc at column u (bisection in phi).
double arcAt(const TargetSpec& spec, const TargetPlacement& place, const Pose& wMc,
             const CameraModel& cam, double h, double phi_left, double phi_right, double u) {
  double a = phi_left, b = phi_right;
  for (int it = 0; it < 60; ++it) {
    const double m = 0.5 * (a + b);
    if (project(cam, wMc, targetSurfacePoint(spec, place, h, m)).x() < u)
      a = m;
    else
      b = m;
  }
  return project(cam, wMc, targetSurfacePoint(spec, place, h, 0.5 * (a + b))).y();
}

// Measured top (h = 0) or bottom (h = H) edge vs the projected circle on inner columns; returns
// the worst difference (px) and the number of columns measured.
std::pair<double, int> edgeError(const cv::Mat& img, const TargetSpec& spec,
                                 const TargetPlacement& place, const Pose& wMc,
                                 const CameraModel& cam, const TargetTruth& t, bool top) {
  const TruthPoint& l = top ? t.far.tl : t.far.bl;
  const TruthPoint& r = top ? t.far.tr : t.far.br;
  const double h = top ? 0.0 : spec.patternHeight();
  double worst = 0;
  int n = 0;
  for (int c = int(std::ceil(l.px.x() + 2)); c <= int(std::floor(r.px.x() - 2)); ++c) {
    const double v = arcAt(spec, place, wMc, cam, h, l.phi, r.phi, c);
    // Skip where the edge is steep (near the corners): one column then spans many rows.
    const double slope = std::abs(arcAt(spec, place, wMc, cam, h, l.phi, r.phi, c + 0.5) -
                                  arcAt(spec, place, wMc, cam, h, l.phi, r.phi, c - 0.5));
    if (slope > 0.5) continue;
    const int g = int(std::lround(v));
    const double e = stepAt(img, c, g - 3, g + 3, false);
    if (!std::isfinite(e)) continue;
    worst = std::max(worst, std::abs(e - v));
    ++n;
  }
  return {worst, n};
}

TEST(RenderedCorners, LevelCameraAtTheEdgeHeightGivesTheTruthCorners) {
  // With the camera level at the height of the pattern's top (or bottom), that circle projects
  // to a straight image row and the corner is the plain intersection of two measured lines.
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  Renderer renderer;
  for (double yaw : {0.0, 1.3, 2.9}) {
    for (bool top : {true, false}) {
      const TargetPlacement place = placeOnSupport(spec, 0.04, 0.9, kFloorY, yaw);
      const double edge_y = place.center_w.y() + (top ? -0.5 : 0.5) * spec.patternHeight();
      const Pose wMc = level({0.0, edge_y, 0.5}, 0.05);
      const RenderScene sc = flatScene(place);
      cv::Mat img;
      ASSERT_EQ(renderer.renderRadiance(sc, cam, wMc, noiseless(), img), RenderStatus::Ok);
      const TargetTruth t = targetTruth(spec, place, wMc, cam);
      ASSERT_TRUE(t.far.allVisible());
      // The edge row: measured on the columns between the silhouettes.
      double sum = 0;
      int n = 0;
      const TruthPoint& l = top ? t.far.tl : t.far.bl;
      const TruthPoint& r = top ? t.far.tr : t.far.br;
      for (int c = int(l.px.x()) + 3; c <= int(r.px.x()) - 3; ++c) {
        const double e = stepAt(img, c, int(l.px.y()) - 3, int(l.px.y()) + 3, false);
        ASSERT_TRUE(std::isfinite(e)) << "column " << c;
        sum += e;
        ++n;
      }
      ASSERT_GT(n, 30);
      const double v_edge = sum / n;
      for (const TruthPoint* corner : {&l, &r}) {
        const auto pts = silhouettePoints(img, spec, place, wMc, cam, corner->phi);
        ASSERT_GT(pts.size(), 30u);
        const Eigen::Vector2d measured(fitLine(pts).u(v_edge), v_edge);
        EXPECT_LT((measured - corner->px).norm(), 0.1)
            << "yaw " << yaw << (top ? " top" : " bottom") << ": measured " << measured.transpose()
            << " truth " << corner->px.transpose();
      }
      // Anti-aliased: the silhouette pixels take values between the plateaus.
      int mixed = 0;
      const int row = int(std::lround(0.5 * (t.far.tl.px.y() + t.far.bl.px.y())));
      for (int c = 0; c < img.cols; ++c) {
        const float v = img.at<float>(row, c);
        mixed += v > 11 && v < 239 && std::abs(v - 148) > 1 && std::abs(v - 79) > 1;
      }
      EXPECT_GE(mixed, 2);
    }
  }
}

TEST(RenderedCorners, EdgesFromAssortedViewsLieOnTheTruthSilhouetteAndArcs) {
  // Any view: the measured silhouette lines pass through the truth corners, and the measured
  // top and bottom edges follow the projected circles; so their meeting points are the corners.
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  Renderer renderer;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  for (int k = 0; k < 12; ++k) {
    // Default sampling (aa 4: 16 samples per edge pixel), then aa 8: the error shrinks with it.
    const int aa = k < 6 ? 4 : 8;
    const double tol = k < 6 ? 0.2 : 0.1;
    const TargetPlacement place =
        placeOnSupport(spec, 0.1 * (U(rng) - 0.5), 1.0, kFloorY, 2 * kPi * U(rng));
    const double az = 0.8 * (U(rng) - 0.5), dist = 0.3 + 0.3 * U(rng);
    const Eigen::Vector3d eye =
        place.center_w +
        Eigen::Vector3d(dist * std::sin(az), 0.25 * (U(rng) - 0.5), -dist * std::cos(az));
    const Pose wMc =
        lookAt(eye, place.center_w + Eigen::Vector3d(0.01, 0, 0), 0.2 * (U(rng) - 0.5));
    const RenderScene sc = flatScene(place);
    cv::Mat img;
    RenderOptions opt = noiseless();
    opt.aa = aa;
    ASSERT_EQ(renderer.renderRadiance(sc, cam, wMc, opt, img), RenderStatus::Ok);
    const TargetTruth t = targetTruth(spec, place, wMc, cam);
    ASSERT_TRUE(t.far.allVisible()) << "view " << k;
    const Line left = fitLine(silhouettePoints(img, spec, place, wMc, cam, t.far.tl.phi));
    const Line right = fitLine(silhouettePoints(img, spec, place, wMc, cam, t.far.tr.phi));
    EXPECT_LT(left.distance(t.far.tl.px), tol) << "view " << k;
    EXPECT_LT(left.distance(t.far.bl.px), tol) << "view " << k;
    EXPECT_LT(right.distance(t.far.tr.px), tol) << "view " << k;
    EXPECT_LT(right.distance(t.far.br.px), tol) << "view " << k;
    for (bool top : {true, false}) {
      const auto [worst, n] = edgeError(img, spec, place, wMc, cam, t, top);
      EXPECT_GT(n, 20) << "view " << k;
      EXPECT_LT(worst, tol) << "view " << k << (top ? " top" : " bottom");
    }
  }
}

TEST(RenderedCorners, EightBitFrameCornersWithinAQuarterPixel) {
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  Renderer renderer;
  const TargetPlacement place = placeOnSupport(spec, -0.03, 0.8, kFloorY, 0.4);
  const Pose wMc = level({0.0, place.center_w.y() - 0.5 * spec.patternHeight(), 0.3});
  std::mt19937 rng(1);
  cv::Mat img8, img;
  ASSERT_EQ(renderer.render(flatScene(place), cam, wMc, noiseless(), rng, img8), RenderStatus::Ok);
  ASSERT_EQ(img8.type(), CV_8UC1);
  img8.convertTo(img, CV_32F);
  const TargetTruth t = targetTruth(spec, place, wMc, cam);
  // Quantised plateaus are flat too; stepAt tolerates 1e-3 differences, exact for integers.
  double sum = 0;
  int n = 0;
  for (int c = int(t.far.tl.px.x()) + 3; c <= int(t.far.tr.px.x()) - 3; ++c) {
    const double e = stepAt(img, c, int(t.far.tl.px.y()) - 3, int(t.far.tl.px.y()) + 3, false);
    if (std::isfinite(e)) sum += e, ++n;
  }
  ASSERT_GT(n, 30);
  const double v_edge = sum / n;
  for (const TruthPoint* corner : {&t.far.tl, &t.far.tr}) {
    const Line line = fitLine(silhouettePoints(img, spec, place, wMc, cam, corner->phi));
    EXPECT_LT((Eigen::Vector2d(line.u(v_edge), v_edge) - corner->px).norm(), 0.25);
  }
}

// Saves a frame for a person to look at when VISGRASP_RENDER_PNG_DIR is set.
void maybeSave(const cv::Mat& img, const std::string& name) {
  if (const char* dir = std::getenv("VISGRASP_RENDER_PNG_DIR"))
    cv::imwrite(std::string(dir) + "/render_" + name + ".png", img);
}

TEST(RenderedScene, FloorWallCanAndLightHaveTheExpectedRadiance) {
  // The parameter-built scene, lit: pixels whose ray (intersected here) meets the floor, the
  // wall or the front of the can have offset + gain * albedo * (ambient + diffuse * n.l).
  ParamSet p;
  p.set("render.floor_contrast", 0);
  p.set("render.wall_contrast", 0);
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const RenderOptions opt = noiseless();
  const RenderScene sc = makeRenderScene(p, spec, 0.05, 1.0, 0.3, kFloorY);
  const Pose wMc = lookAt({0, 0.1, 0.2}, sc.placement.center_w, 0.1);
  Renderer renderer;
  cv::Mat img;
  ASSERT_EQ(renderer.renderRadiance(sc, cam, wMc, opt, img), RenderStatus::Ok);
  const Eigen::Vector3d l = sc.light.towards_light_w.normalized();
  auto lit = [&](double albedo, const Eigen::Vector3d& n) {
    return opt.offset +
           opt.gain * albedo * (sc.light.ambient + sc.light.diffuse * std::max(0.0, n.dot(l)));
  };
  const Eigen::Vector3d wall_n = sc.wall.normal_w;
  const double wall_w = wall_n.dot(sc.wall.point_w);
  // What the ray through (u, v) meets first: 0 floor, 1 wall, 2 the can's side (front band V2).
  auto hit = [&](double u, double v, double& value) {
    const Eigen::Vector3d d =
        wMc.R * Eigen::Vector3d((u - cam.cx) / cam.lx, (v - cam.cy) / cam.ly, 1);
    const Eigen::Vector3d o = wMc.t;
    // Cylinder in plan view.
    const Eigen::Vector3d c = sc.placement.center_w;
    const double a = d.x() * d.x() + d.z() * d.z();
    const double b = (o.x() - c.x()) * d.x() + (o.z() - c.z()) * d.z();
    const double cc =
        std::pow(o.x() - c.x(), 2) + std::pow(o.z() - c.z(), 2) - std::pow(spec.radius(), 2);
    const double disc = b * b - a * cc;
    if (disc > 0) {
      const double t1 = (-b - std::sqrt(disc)) / a, t2 = (-b + std::sqrt(disc)) / a;
      auto height = [&](double t) {
        return o.y() + t * d.y() - c.y() + 0.5 * spec.patternHeight();
      };
      const double h = height(t1);
      if (t1 > 0 && h > spec.bandTop(1) && h < spec.bandBottom(1)) {  // white band V2
        const Eigen::Vector3d p_w = o + t1 * d;
        value = lit(1.0, Eigen::Vector3d(p_w.x() - c.x(), 0, p_w.z() - c.z()).normalized());
        return 2;
      }
      // Elsewhere on the can (side or lid): the ray's stretch inside the cylinder's plan
      // circle overlaps the can's heights.
      const double h_lo = std::min(height(t1), height(t2)), h_hi = std::max(height(t1), height(t2));
      if (t2 > 0 && h_hi > -spec.pattern_top - 1e-3 &&
          h_lo < spec.can_height - spec.pattern_top + 1e-3)
        return -1;
    }
    const double tf = d.y() > 0 ? (sc.floor_y - o.y()) / d.y() : 1e30;
    const double tw = wall_n.dot(d) < 0 ? (wall_w - wall_n.dot(o)) / wall_n.dot(d) : 1e30;
    if (tf < tw) {
      value = lit(sc.floor.albedo, {0, -1, 0});
      return 0;
    }
    value = lit(sc.wall.look.albedo, wall_n);
    return 1;
  };
  int counts[3] = {0, 0, 0};
  for (int v = 2; v < cam.height - 2; v += 7) {
    for (int u = 2; u < cam.width - 2; u += 7) {
      double value = 0, other = 0;
      const int id = hit(u, v, value);
      if (id < 0) continue;
      // Only where the whole pixel sees the same surface.
      bool uniform = true;
      for (double du : {-0.5, 0.5})
        for (double dv : {-0.5, 0.5}) uniform = uniform && hit(u + du, v + dv, other) == id;
      if (!uniform) continue;
      EXPECT_NEAR(img.at<float>(v, u), value, id == 2 ? 0.5 : 1e-3) << u << "," << v;
      ++counts[id];
    }
  }
  EXPECT_GT(counts[0], 100);
  EXPECT_GT(counts[1], 100);
  EXPECT_GT(counts[2], 5);
}

TEST(RenderedScene, TableSupportsTheCanAndDefaultScenesLookRight) {
  // A table top under the can: the pixel just below the can's bottom centre is the table's.
  ParamSet p;
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const double table_y = 0.12;  // 33 cm above the floor
  const RenderScene sc = makeRenderScene(p, spec, 0.0, 0.9, 0.0, table_y);
  ASSERT_FALSE(sc.boxes.empty());
  EXPECT_EQ(checkScene(sc), "");
  const Pose wMc = lookAt({0, -0.05, 0.3}, {0, table_y - 0.04, 0.9});
  Renderer renderer;
  cv::Mat img;
  ASSERT_EQ(renderer.renderRadiance(sc, cam, wMc, noiseless(), img), RenderStatus::Ok);
  const Eigen::Vector2d foot = project(cam, wMc, {0, table_y, 0.9 - spec.radius() - 0.01});
  const double expected =
      10 + 230 * p.get("render.table_albedo") *
               (sc.light.ambient +
                sc.light.diffuse * std::max(0.0, -sc.light.towards_light_w.normalized().y()));
  EXPECT_NEAR(img.at<float>(int(std::lround(foot.y())) + 2, int(std::lround(foot.x()))), expected,
              1e-3);
  // Frames to look at (VISGRASP_RENDER_PNG_DIR): the default scene from the robot's start,
  // close up, on the table, and seen from behind with motion blur.
  std::mt19937 rng(3);
  RenderOptions opt = RenderOptions::fromParams(p);
  cv::Mat frame;
  const RenderScene floor_scene = makeRenderScene(p, spec, 0.1, 1.0, 0.0, kFloorY);
  ASSERT_EQ(
      renderer.render(floor_scene, cam, lookAt({0, 0.06, 0}, {0.1, 0.3, 1.0}), opt, rng, frame),
      RenderStatus::Ok);
  maybeSave(frame, "floor_1m");
  ASSERT_EQ(renderer.render(sc, cam, wMc, opt, rng, frame), RenderStatus::Ok);
  maybeSave(frame, "table");
  const TargetPlacement& tp = sc.placement;
  ASSERT_EQ(
      renderer.render(sc, cam, level(tp.center_w + Eigen::Vector3d(0, 0, -0.16)), opt, rng, frame),
      RenderStatus::Ok);
  maybeSave(frame, "near");
  opt.blur_samples = 12;
  const Pose from = lookAt(tp.center_w + Eigen::Vector3d(0.03, -0.1, 0.5), tp.center_w);
  const Pose to = lookAt(tp.center_w + Eigen::Vector3d(-0.03, -0.1, 0.5), tp.center_w);
  ASSERT_EQ(renderer.render(sc, cam, to, opt, rng, frame, &from), RenderStatus::Ok);
  maybeSave(frame, "behind_blur");
}

TEST(RenderedFrame, GainOffsetNoiseAndSeeds) {
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const TargetPlacement place = placeOnSupport(spec, 0, 0.8, kFloorY);
  const RenderScene sc = flatScene(place);
  const Pose wMc = lookAt({0, 0.2, 0.3}, place.center_w);
  Renderer renderer;
  RenderOptions a = noiseless(), b = noiseless();
  b.gain = 180;
  b.offset = 30;
  cv::Mat ia, ib;
  ASSERT_EQ(renderer.renderRadiance(sc, cam, wMc, a, ia), RenderStatus::Ok);
  ASSERT_EQ(renderer.renderRadiance(sc, cam, wMc, b, ib), RenderStatus::Ok);
  cv::Mat ra = (ia - a.offset) / a.gain, rb = (ib - b.offset) / b.gain;
  EXPECT_LT(cv::norm(ra, rb, cv::NORM_INF), 1e-5);
  // Noise: zero mean, the requested sigma, fixed by the seed.
  RenderOptions n = noiseless();
  n.noise_sigma = 3.0;
  std::mt19937 s1(42), s2(42), s3(43);
  cv::Mat clean, f1, f2, f3;
  ASSERT_EQ(renderer.render(sc, cam, wMc, noiseless(), s1, clean), RenderStatus::Ok);
  s1.seed(42);
  ASSERT_EQ(renderer.render(sc, cam, wMc, n, s1, f1), RenderStatus::Ok);
  ASSERT_EQ(renderer.render(sc, cam, wMc, n, s2, f2), RenderStatus::Ok);
  ASSERT_EQ(renderer.render(sc, cam, wMc, n, s3, f3), RenderStatus::Ok);
  EXPECT_EQ(cv::norm(f1, f2, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(f1, f3, cv::NORM_L1), 0.0);
  cv::Mat diff;
  cv::subtract(f1, clean, diff, cv::noArray(), CV_64F);
  cv::Scalar mean, sd;
  cv::meanStdDev(diff, mean, sd);
  EXPECT_NEAR(mean[0], 0.0, 0.05);
  // Rounding adds 1/12 grey^2 of variance on top of sigma^2.
  EXPECT_NEAR(sd[0], std::sqrt(9.0 + 1.0 / 12), 0.1);
  // The next frame from the same generator differs (fresh noise).
  ASSERT_EQ(renderer.render(sc, cam, wMc, n, s2, f2), RenderStatus::Ok);
  EXPECT_GT(cv::norm(f1, f2, cv::NORM_L1), 0.0);
}

TEST(RenderedFrame, EightBitFrameIsTheRoundedClampedRadiance) {
  // Without noise the 8-bit frame is the radiance rounded to nearest and clamped to 0..255, at
  // every column (widths that do and do not fill whole blocks of 16) and where a high gain
  // saturates the white print.
  const TargetSpec spec = defaultTargetSpec();
  const TargetPlacement place = placeOnSupport(spec, 0, 0.8, kFloorY);
  const RenderScene sc = flatScene(place);
  const Pose wMc = lookAt({0, 0.2, 0.3}, place.center_w);
  for (int width : {640, 650, 7}) {
    CameraModel cam;
    cam.width = width;
    cam.cx = 0.5 * (width - 1);
    RenderOptions opt = noiseless();
    opt.gain = 400;
    Renderer renderer;
    std::mt19937 rng(5);
    cv::Mat radiance, frame;
    ASSERT_EQ(renderer.renderRadiance(sc, cam, wMc, opt, radiance), RenderStatus::Ok);
    ASSERT_EQ(renderer.render(sc, cam, wMc, opt, rng, frame), RenderStatus::Ok);
    ASSERT_EQ(frame.cols, width);
    int saturated = 0, mismatched = 0;
    for (int j = 0; j < frame.rows; ++j)
      for (int i = 0; i < width; ++i) {
        const double v = radiance.at<float>(j, i);
        const int expected = int(std::floor(std::clamp(v, 0.0, 255.0) + 0.5));
        saturated += v > 255;
        mismatched += frame.at<uint8_t>(j, i) != expected;
      }
    EXPECT_EQ(mismatched, 0) << "width " << width;
    if (width > 100) {
      EXPECT_GT(saturated, 100) << "width " << width;
    }
  }
}

TEST(RenderedFrame, MotionBlurPutsTheEdgeMidwayBetweenTheShutterPoses) {
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const TargetPlacement place = placeOnSupport(spec, 0, 0.8, kFloorY);
  const RenderScene sc = flatScene(place);
  const Eigen::Vector3d eye = place.center_w + Eigen::Vector3d(0, 0, -0.4);
  const Pose open = level(eye + Eigen::Vector3d(-0.005, 0, 0));
  const Pose close = level(eye + Eigen::Vector3d(0.005, 0, 0));  // 10 mm: about 14 px
  Renderer renderer;
  RenderOptions opt = noiseless();
  opt.blur_samples = 16;
  opt.exposure_fraction = 1;  // the shutter is open from the previous frame's pose on
  cv::Mat a, b, blur;
  ASSERT_EQ(renderer.renderRadiance(sc, cam, open, opt, a), RenderStatus::Ok);  // no open pose
  ASSERT_EQ(renderer.renderRadiance(sc, cam, close, opt, b), RenderStatus::Ok);
  ASSERT_EQ(renderer.renderRadiance(sc, cam, close, opt, blur, &open), RenderStatus::Ok);
  const TargetTruth ta = targetTruth(spec, place, open, cam),
                    tb = targetTruth(spec, place, close, cam);
  // Rows in V2 (white against the wall): the blurred edge is a ramp, its centre the mean.
  const int row = int(std::lround(
      project(cam, close, targetSurfacePoint(spec, place, spec.bandTop(1) + 0.007, ta.far.tl.phi))
          .y()));
  const int lo = int(std::min(ta.far.tl.px.x(), tb.far.tl.px.x())) - 4;
  const int hi = int(std::max(ta.far.tl.px.x(), tb.far.tl.px.x())) + 4;
  const double ea = stepAt(a, row, lo, hi, true), eb = stepAt(b, row, lo, hi, true);
  const double eblur = stepAt(blur, row, lo, hi, true, hi - lo);
  ASSERT_TRUE(std::isfinite(ea) && std::isfinite(eb) && std::isfinite(eblur));
  EXPECT_GT(std::abs(ea - eb), 10);
  EXPECT_NEAR(eblur, 0.5 * (ea + eb), 0.2);
  int ramp = 0;
  for (int c = lo; c <= hi; ++c) {
    const float v = blur.at<float>(row, c);
    ramp += v > 149 && v < 239;
  }
  EXPECT_GT(ramp, 10);
}

TEST(RenderedFrame, MotionBlurLengthIsTheMotionDuringTheExposure) {
  // The camera slides sideways at constant speed, 20 mm per frame (about 28 px of image motion);
  // the shutter is open over the last fraction f of the frame. The blurred silhouette is a ramp
  // from where the truth puts it when the shutter opens to where it is at the frame's pose: its
  // centre is their mean and its width speed * exposure.
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const TargetPlacement place = placeOnSupport(spec, 0, 0.8, kFloorY);
  const RenderScene sc = flatScene(place);
  const Eigen::Vector3d eye = place.center_w + Eigen::Vector3d(0, 0, -0.4);
  const double travel = 0.02;  // m per frame, along +x
  const Pose prev = level(eye + Eigen::Vector3d(-0.5 * travel, 0, 0));
  const Pose now = level(eye + Eigen::Vector3d(0.5 * travel, 0, 0));
  Renderer renderer;
  RenderOptions opt = noiseless();
  opt.blur_samples = 32;
  cv::Mat sharp, blur;
  ASSERT_EQ(renderer.renderRadiance(sc, cam, now, opt, sharp), RenderStatus::Ok);
  const double u_now = targetTruth(spec, place, now, cam).far.tl.px.x();
  const double u_prev = targetTruth(spec, place, prev, cam).far.tl.px.x();
  ASSERT_GT(std::abs(u_now - u_prev), 25);
  // A row in V2 (white against the wall); a level camera's silhouette is the column of tl.
  const int row = int(std::lround(
      project(cam, now, targetSurfacePoint(spec, place, spec.bandTop(1) + 0.007, 0)).y()));
  for (double f : {0.25, 0.5}) {
    opt.exposure_fraction = f;
    ASSERT_EQ(renderer.renderRadiance(sc, cam, now, opt, blur, &prev), RenderStatus::Ok);
    const Pose open = level(eye + Eigen::Vector3d((0.5 - f) * travel, 0, 0));
    const double u_open = targetTruth(spec, place, open, cam).far.tl.px.x();
    const double width = std::abs(u_now - u_open);
    EXPECT_NEAR(width, f * std::abs(u_now - u_prev), 0.1 * f * std::abs(u_now - u_prev));
    const int lo = int(std::min(u_open, u_now)) - 4, hi = int(std::max(u_open, u_now)) + 5;
    const double centre = stepAt(blur, row, lo, hi, true, hi - lo);
    ASSERT_TRUE(std::isfinite(centre)) << "f " << f;
    EXPECT_NEAR(centre, 0.5 * (u_open + u_now), 0.2) << "f " << f;
    int ramp = 0;  // pixels strictly between the wall and the white band
    for (int c = lo; c <= hi; ++c) {
      const float v = blur.at<float>(row, c);
      ramp += v > 10 + 230 * 0.6 + 0.5 && v < 10 + 230 * 1.0 - 0.5;
    }
    EXPECT_GE(ramp, width - 1) << "f " << f;
    EXPECT_LE(ramp, width + 2) << "f " << f;
    // Outside the ramp the frame is the sharp one.
    EXPECT_LT(cv::norm(blur.row(row).colRange(0, lo), sharp.row(row).colRange(0, lo), cv::NORM_INF),
              1e-3);
  }
  // A shutter open for no time: the sharp frame at the frame's pose.
  opt.exposure_fraction = 0;
  ASSERT_EQ(renderer.renderRadiance(sc, cam, now, opt, blur, &prev), RenderStatus::Ok);
  EXPECT_LT(cv::norm(blur, sharp, cv::NORM_INF), 1e-3);
}

TEST(RenderedFrame, TargetBehindOrOutOfViewLeavesOnlyTheBackground) {
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const TargetPlacement place = placeOnSupport(spec, 0, 0.8, kFloorY);
  RenderScene sc = flatScene(place);
  sc.wall = wallBehind(place, {0, 0, 2}, 1.0, {0.6, 0.0, 0.5});  // at z = -0.2, facing +z
  sc.background_albedo = 0.5;
  Renderer renderer;
  cv::Mat img;
  double lo = 0, hi = 0;
  for (const Pose& wMc : {lookAt({0, 0.1, 0.3}, {0, 0.1, -1}),  // away
                          lookAt({0, 0.1, 0.3}, Eigen::Vector3d(1, 0.1, 0.5)),
                          level({0, 0.1, 0.8 + 0.2})}) {  // past it
    ASSERT_EQ(renderer.renderRadiance(sc, cam, wMc, noiseless(), img), RenderStatus::Ok);
    cv::minMaxLoc(img, &lo, &hi);
    // Floor 0.3 and wall 0.6 only: nothing of the black bands or the white paper.
    EXPECT_GE(lo, 10 + 230 * 0.3 - 1e-3);
    EXPECT_LE(hi, 10 + 230 * 0.6 + 1e-3);
    EXPECT_FALSE(targetTruth(spec, place, wMc, cam).far.allVisible());
  }
}

TEST(RenderedFrame, ARendererKeepsNothingOfOneFrameInTheNext) {
  // A renderer keeps its working rows from frame to frame: whatever came before (another camera
  // size, supersampling, motion blur, a bad pose), a frame is the one a new renderer gives.
  const TargetSpec spec = defaultTargetSpec();
  const TargetPlacement place = placeOnSupport(spec, 0.02, 0.8, kFloorY, 0.4);
  const RenderScene sc = flatScene(place);
  CameraModel small;
  small.width = 323, small.height = 241, small.cx = 161, small.cy = 120;
  RenderOptions fine = noiseless(), blur = noiseless();
  fine.aa = 8;
  blur.blur_samples = 3;
  const Pose near = lookAt({0.03, 0.12, 0.55}, place.center_w, 0.1);
  const Pose far = level({-0.05, 0.05, 0.1}, 0.1);
  Pose bad = far;
  bad.t.x() = kNaN;
  struct View {
    CameraModel cam;
    Pose pose;
    RenderOptions opt;
    const Pose* prev;
  };
  const std::vector<View> views = {{CameraModel{}, near, fine, nullptr},
                                   {small, far, noiseless(), nullptr},
                                   {CameraModel{}, far, blur, &near},
                                   {CameraModel{}, bad, noiseless(), nullptr},
                                   {small, near, blur, &far},
                                   {CameraModel{}, near, noiseless(), nullptr}};
  Renderer kept;
  for (size_t k = 0; k < views.size(); ++k) {
    const View& v = views[k];
    Renderer fresh;
    cv::Mat a, b;
    const RenderStatus sa = kept.renderRadiance(sc, v.cam, v.pose, v.opt, a, v.prev);
    ASSERT_EQ(sa, fresh.renderRadiance(sc, v.cam, v.pose, v.opt, b, v.prev)) << "view " << k;
    ASSERT_EQ(a.size(), b.size()) << "view " << k;
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << "view " << k;
    EXPECT_GT(cv::norm(a, cv::NORM_INF), sa == RenderStatus::Ok ? 100.0 : -1.0) << "view " << k;
  }
  Renderer moved = std::move(kept);  // a renderer moved from still renders
  cv::Mat a, b;
  ASSERT_EQ(kept.renderRadiance(sc, CameraModel{}, near, fine, a), RenderStatus::Ok);
  ASSERT_EQ(moved.renderRadiance(sc, CameraModel{}, near, fine, b), RenderStatus::Ok);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(RenderedFrame, ARepeatedViewGivesTheFrameAFullRenderGives) {
  // A renderer reuses the radiance of a view it rendered last: the frame must be the one a new
  // renderer gives with the same generator state, and any change of what is seen, or of how it
  // is imaged, must be rendered again.
  const TargetSpec spec = defaultTargetSpec();
  const TargetPlacement place = placeOnSupport(spec, 0.02, 0.8, kFloorY, 0.4);
  RenderScene scene = makeRenderScene(ParamSet{}, spec, 0.02, 0.8, 0.4, kFloorY);
  CameraModel cam;
  Pose wMc = lookAt({0.03, 0.12, 0.55}, place.center_w, 0.1);
  RenderOptions opt;
  std::optional<Pose> prev;
  Renderer kept;
  std::mt19937 rng(7);
  auto check = [&](const std::string& what) {
    for (int repeat = 0; repeat < 2; ++repeat) {  // the change, then the same view again
      std::mt19937 fresh_rng = rng;
      Renderer fresh;
      cv::Mat a, b;
      const Pose* p = prev ? &*prev : nullptr;
      ASSERT_EQ(kept.render(scene, cam, wMc, opt, rng, a, p), RenderStatus::Ok) << what;
      ASSERT_EQ(fresh.render(scene, cam, wMc, opt, fresh_rng, b, p), RenderStatus::Ok) << what;
      ASSERT_EQ(a.size(), b.size()) << what;
      EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << what << (repeat ? ", repeated" : "");
    }
  };
  check("first frame");
  scene.placement.center_w.x() += 1e-4;
  check("target moved");
  scene.target.stripe_count = 10;
  check("target printed otherwise");
  scene.floor.contrast = 0.5;
  check("floor");
  scene.wall.look.albedo = 0.3;
  check("wall");
  scene.boxes = tableBoxes(0.02, 0.8, kFloorY - 0.1, kFloorY, 0.2, 0.02, 0.4);
  check("a table");
  scene.light.diffuse = 0.2;
  check("light");
  scene.cap_albedo = 0.2;
  check("lid");
  cam.lx += 1;
  check("camera");
  wMc.t.y() += 1e-3;
  check("camera moved");
  opt.gain = 200;
  check("gain");
  opt.aa = 2;
  check("supersampling");
  opt.noise_sigma = 5;
  check("noise");
  opt.blur_samples = 3;
  prev = wMc;
  prev->t.z() -= 0.01;
  check("motion blur");
  prev->t.z() -= 0.01;
  check("previous pose");
  // A bad frame in between: the next good one is rendered, not taken from before it.
  cv::Mat black;
  Pose bad = wMc;
  bad.t.x() = kNaN;
  EXPECT_EQ(kept.render(scene, cam, bad, opt, rng, black), RenderStatus::BadPose);
  check("after a bad pose");
}

TEST(RenderedFrame, BadInputGivesAStatusAndABlackFrame) {
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam;
  const TargetPlacement place = placeOnSupport(spec, 0, 0.8, kFloorY);
  const RenderScene sc = flatScene(place);
  const Pose good = lookAt({0, 0.1, 0.3}, place.center_w);
  Renderer renderer;
  std::mt19937 rng(1);
  cv::Mat img;
  auto black = [&] {
    return img.rows == cam.height && img.cols == cam.width && img.type() == CV_8UC1 &&
           cv::countNonZero(img) == 0;
  };
  Pose bad = good;
  bad.t.y() = kNaN;
  EXPECT_EQ(renderer.render(sc, cam, bad, RenderOptions{}, rng, img), RenderStatus::BadPose);
  EXPECT_TRUE(black());
  bad = good;
  bad.R(0, 0) = 2;  // not a rotation
  EXPECT_EQ(renderer.render(sc, cam, bad, RenderOptions{}, rng, img), RenderStatus::BadPose);
  EXPECT_TRUE(black());
  bad = good;
  bad.R(2, 1) = kNaN;
  RenderOptions blur;
  blur.blur_samples = 4;
  EXPECT_EQ(renderer.render(sc, cam, good, blur, rng, img, &bad), RenderStatus::BadPose);
  EXPECT_TRUE(black());
  RenderScene broken = sc;
  broken.placement.center_w.x() = kNaN;
  EXPECT_NE(checkScene(broken).find("placement"), std::string::npos);
  EXPECT_EQ(renderer.render(broken, cam, good, RenderOptions{}, rng, img), RenderStatus::BadScene);
  EXPECT_TRUE(black());
  broken = sc;
  broken.target.bands[4] = 0.02;  // V5 != V1
  EXPECT_NE(checkScene(broken).find("bands_mm"), std::string::npos);
  EXPECT_EQ(renderer.render(broken, cam, good, RenderOptions{}, rng, img), RenderStatus::BadScene);
  broken = sc;
  broken.wall.normal_w = {0, 1, 0};
  EXPECT_NE(checkScene(broken).find("wall"), std::string::npos);
  CameraModel bad_cam = cam;
  bad_cam.lx = kNaN;
  EXPECT_EQ(renderer.render(sc, bad_cam, good, RenderOptions{}, rng, img), RenderStatus::BadCamera);
  EXPECT_TRUE(black());
  bad_cam = cam;
  bad_cam.width = 0;
  EXPECT_EQ(renderer.render(sc, bad_cam, good, RenderOptions{}, rng, img), RenderStatus::BadCamera);
  EXPECT_TRUE(img.empty());
  EXPECT_STRNE(renderStatusText(RenderStatus::BadPose), renderStatusText(RenderStatus::Ok));
  // Odd but legal: inside the can, and very far away: frames, no crash.
  EXPECT_EQ(renderer.render(sc, cam, level(place.center_w), RenderOptions{}, rng, img),
            RenderStatus::Ok);
  EXPECT_EQ(renderer.render(sc, cam, level({0, 0.1, -1e6}), RenderOptions{}, rng, img),
            RenderStatus::Ok);
  EXPECT_EQ(img.rows, cam.height);
}

// A photo's box filter is the mean of the texels the box covers (each by its covered area),
// counted here texel by texel over the repeated image; narrower boxes are widened to one texel
// (bilinear interpolation between texel centres).
TEST(PhotoTexture, BoxIsTheMeanOfTheTexelsItCovers) {
  cv::Mat grey(5, 7, CV_8UC1);
  std::mt19937 rng(3);
  for (int j = 0; j < grey.rows; ++j)
    for (int i = 0; i < grey.cols; ++i) grey.at<uint8_t>(j, i) = uint8_t(20 + rng() % 230);
  const double mean = cv::mean(grey)[0];
  const PhotoTexture photo(grey);
  auto texel = [&](int i, int j) {
    const int w = grey.cols, h = grey.rows;
    return grey.at<uint8_t>(((j % h) + h) % h, ((i % w) + w) % w) / mean;
  };
  auto brute = [&](double s0, double s1, double t0, double t1) {
    double sum = 0;
    for (int j = int(std::floor(t0)); j < int(std::ceil(t1)); ++j)
      for (int i = int(std::floor(s0)); i < int(std::ceil(s1)); ++i) {
        const double cover_s = std::min(s1, i + 1.0) - std::max(s0, double(i));
        const double cover_t = std::min(t1, j + 1.0) - std::max(t0, double(j));
        sum += cover_s * cover_t * texel(i, j);
      }
    return sum / ((s1 - s0) * (t1 - t0));
  };
  std::uniform_real_distribution<double> U(-30, 30), W(1, 25);
  for (int k = 0; k < 200; ++k) {
    const double s0 = U(rng), t0 = U(rng), s1 = s0 + W(rng), t1 = t0 + W(rng);
    EXPECT_NEAR(photo.box(s0, s1, t0, t1), brute(s0, s1, t0, t1), 1e-9) << k;
  }
  // The whole period, anywhere: the mean (1).
  EXPECT_NEAR(photo.box(-3.5, 3.5, 11.25, 16.25), 1.0, 1e-12);
  // A point at a texel's centre is the texel; midway between two, their mean.
  EXPECT_NEAR(photo.box(2.5, 2.5, 1.5, 1.5), texel(2, 1), 1e-6);  // float texels
  EXPECT_NEAR(photo.box(3, 3, 1.5, 1.5), 0.5 * (texel(2, 1) + texel(3, 1)), 1e-6);
  EXPECT_NEAR(photo.box(-0.5, -0.5, 0.5, 0.5), texel(-1, 0), 1e-6);
}

// A photo key that names no readable image refuses the scene, naming the key and the path.
TEST(PhotoTexture, MissingOrCorruptFilesAreRefusedNamingKeyAndPath) {
  const std::string missing = "/nonexistent/floor-photo.png";
  const std::string corrupt = (std::filesystem::temp_directory_path() / "visgrasp-bad.png").string();
  {
    std::ofstream(corrupt) << "not an image";
  }
  for (const auto& [key, path] : {std::pair{"render.floor_texture", missing},
                                  std::pair{"render.wall_texture", corrupt}}) {
    ParamSet p;
    p.setFromText(key, path, "test");
    try {
      makeRenderScene(p, defaultTargetSpec(), 0, 1, 0, kFloorY);
      ADD_FAILURE() << key << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(corrupt);
  EXPECT_THROW(PhotoTexture(cv::Mat::zeros(4, 4, CV_8UC1)), ConfigError);  // all black
  EXPECT_THROW(PhotoTexture(cv::Mat(1, 9, CV_8UC1, cv::Scalar(9))), ConfigError);
}

// A photo of one grey level is the plain surface: the same image as the untextured scene.
TEST(RenderedLooks, UniformPhotoIsThePlainSurface) {
  const TargetPlacement place = placeOnSupport(defaultTargetSpec(), 0.05, 0.8, kFloorY, 0.3);
  RenderScene plain = flatScene(place);
  plain.light = LightSpec{};  // lit, so that the floor and wall differ in shade too
  RenderScene photo = plain;
  const auto flat = std::make_shared<const PhotoTexture>(cv::Mat(40, 60, CV_8UC1, cv::Scalar(90)));
  photo.floor.photo = photo.wall.look.photo = flat;
  photo.floor.contrast = photo.wall.look.contrast = 0.4;  // unused with a photo
  const CameraModel cam;
  const Pose wMc = lookAt({0, 0.15, 0}, place.center_w, 0.15);
  Renderer r;
  cv::Mat a, b;
  ASSERT_EQ(r.renderRadiance(plain, cam, wMc, noiseless(), a), RenderStatus::Ok);
  ASSERT_EQ(r.renderRadiance(photo, cam, wMc, noiseless(), b), RenderStatus::Ok);
  double worst = 0;
  cv::minMaxLoc(cv::abs(a - b), nullptr, &worst);
  EXPECT_LT(worst, 1e-3);
}

// A photographed floor: where a pixel covers many texels it is their mean (no aliasing at a
// distance: the box filter over the pixel's footprint, whose area is computed here from the
// rays through the pixel's corners), where it covers less than a texel the photo's own texels
// show (the grey levels spread as the photo's do).
TEST(RenderedLooks, PhotoFloorIsFilteredOverEachPixel) {
  cv::Mat grey(256, 256, CV_8UC1);
  std::mt19937 rng(5);
  for (int j = 0; j < grey.rows; ++j)
    for (int i = 0; i < grey.cols; ++i) grey.at<uint8_t>(j, i) = uint8_t(40 + rng() % 180);
  RenderScene sc = flatScene(placeOnSupport(defaultTargetSpec(), 0, 50, kFloorY, 0));  // far off
  sc.wall.enabled = false;
  sc.floor.photo = std::make_shared<const PhotoTexture>(grey);
  sc.floor.photo_width = 0.5;  // 2 mm texels
  const double texel = sc.floor.photo_width / grey.cols, flat = 10 + 230 * sc.floor.albedo;
  const CameraModel cam;
  const Pose wMc = level({0, 0.05, 0}, 0);  // 0.4 m above the floor: near rows to the horizon
  const Pose pitched = lookAt({0, 0.05, 0}, {0, kFloorY, 0.2});  // looking down, close
  Renderer r;
  for (const Pose& pose : {wMc, pitched}) {
    cv::Mat img;
    ASSERT_EQ(r.renderRadiance(sc, cam, pose, noiseless(), img), RenderStatus::Ok);
    auto floorAt = [&](double u, double v, Eigen::Vector3d& p) {
      const Eigen::Vector3d d =
          pose.R * Eigen::Vector3d((u - cam.cx) / cam.lx, (v - cam.cy) / cam.ly, 1);
      if (!(d.y() > 0)) return false;
      p = pose.t + (kFloorY - pose.t.y()) / d.y() * d;
      return true;
    };
    std::vector<double> many, few;  // relative deviation from the mean
    for (int v = 0; v < cam.height; v += 3)
      for (int u = 0; u < cam.width; u += 5) {
        Eigen::Vector3d c[4];
        if (!floorAt(u - 0.5, v - 0.5, c[0]) || !floorAt(u + 0.5, v - 0.5, c[1]) ||
            !floorAt(u - 0.5, v + 0.5, c[2]) || !floorAt(u + 0.5, v + 0.5, c[3]))
          continue;
        const double area =  // the footprint quadrilateral, in texels
            0.5 * std::abs((c[3] - c[0]).cross(c[1] - c[2]).y()) / (texel * texel);
        const double dev = img.at<float>(v, u) / flat - 1;
        if (area > 400) many.push_back(dev);
        if (area < 0.3) few.push_back(dev);
      }
    double spread_many = 0, spread_few = 0;
    for (double d : many) spread_many = std::max(spread_many, std::abs(d));
    for (double d : few) spread_few += d * d;
    if (!many.empty()) {
      EXPECT_LT(spread_many, 0.2) << many.size();  // iid texels, >= 400: sd under 2 %
    }
    if (!few.empty()) {
      // The photo's relative spread (texels uniform over 40..219): sd 0.40; bilinear between
      // texel centres lowers it.
      EXPECT_GT(std::sqrt(spread_few / double(few.size())), 0.2) << few.size();
    }
    EXPECT_GT(many.size() + few.size(), 500u);
  }
}

// Highlights: on the white band V2 (the print) and the aluminium below the print, pixels wholly
// on the can's side have the Lambert radiance plus gain * diffuse * gloss * max(0, n.h)^n, with
// the normal and the half vector of the ray through the pixel's centre computed here.
TEST(RenderedLooks, HighlightsFollowBlinnPhong) {
  TargetSpec spec = defaultTargetSpec();
  spec.can_height = 0.16, spec.pattern_top = 0.03;  // a taller can: 2 cm of aluminium each end
  const TargetPlacement place = placeOnSupport(spec, 0.0, 0.35, kFloorY, 0.4);
  RenderScene sc = flatScene(place);
  sc.target = spec;
  sc.light.ambient = 0.3;
  sc.light.diffuse = 0.6;
  sc.light.towards_light_w = Eigen::Vector3d(0.3, 0, -1).normalized();  // behind the camera
  sc.print_gloss = {0.2, 8};
  sc.metal_gloss = {0.8, 40};
  const CameraModel cam;
  const RenderOptions opt = noiseless();
  const Pose wMc = level({0, place.center_w.y() + 0.01, 0}, 0);
  Renderer r;
  cv::Mat img, matte;
  ASSERT_EQ(r.renderRadiance(sc, cam, wMc, opt, img), RenderStatus::Ok);
  const Eigen::Vector3d l = sc.light.towards_light_w;
  // The side point seen through (u, v) and its height h below the top of V1, if any.
  auto side = [&](double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n, double& h) {
    const Eigen::Vector3d d =
        wMc.R * Eigen::Vector3d((u - cam.cx) / cam.lx, (v - cam.cy) / cam.ly, 1);
    const Eigen::Vector3d o = wMc.t - place.center_w;
    const double a = d.x() * d.x() + d.z() * d.z(), b = o.x() * d.x() + o.z() * d.z();
    const double disc = b * b - a * (o.x() * o.x() + o.z() * o.z() - spec.radius() * spec.radius());
    if (disc <= 0) return false;
    const double t = (-b - std::sqrt(disc)) / a;
    p = wMc.t + t * d;
    n = Eigen::Vector3d(p.x() - place.center_w.x(), 0, p.z() - place.center_w.z()).normalized();
    h = p.y() - place.center_w.y() + 0.5 * spec.patternHeight();
    return true;
  };
  const double below_print = spec.patternHeight() + spec.quiet;
  auto region = [&](double h) {  // 0 white band V2, 1 aluminium below the print, -1 elsewhere
    if (h > spec.bandTop(1) + 1e-3 && h < spec.bandBottom(1) - 1e-3) return 0;
    if (h > below_print + 1e-3 && h < spec.can_height - spec.pattern_top - 1e-3) return 1;
    return -1;
  };
  int counts[2] = {0, 0};
  double peak[2] = {0, 0};
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      Eigen::Vector3d p, n, q, m;
      double h, hq;
      if (!side(u, v, p, n, h) || region(h) < 0) continue;
      bool whole = true;  // the pixel's corners on the same region, not near the silhouette
      for (double du : {-0.5, 0.5})
        for (double dv : {-0.5, 0.5})
          whole = whole && side(u + du, v + dv, q, m, hq) && region(hq) == region(h) &&
                  m.dot((wMc.t - q).normalized()) > 0.3;
      if (!whole) continue;
      const int k = region(h);
      const Gloss& g = k == 0 ? sc.print_gloss : sc.metal_gloss;
      const double albedo = k == 0 ? 1.0 : spec.can_albedo;
      const Eigen::Vector3d half = (l + (wMc.t - p).normalized()).normalized();
      const double gloss = n.dot(l) > 0 ? g.strength * std::pow(std::max(0.0, n.dot(half)), g.shininess) : 0;
      const double expected = opt.offset + opt.gain * (albedo * (sc.light.ambient +
                                                                 sc.light.diffuse * std::max(0.0, n.dot(l))) +
                                                       sc.light.diffuse * gloss);
      EXPECT_NEAR(img.at<float>(v, u), expected, 0.5 + 0.02 * opt.gain * sc.light.diffuse * g.strength)
          << u << "," << v << " region " << k;
      peak[k] = std::max(peak[k], opt.gain * sc.light.diffuse * gloss);
      ++counts[k];
    }
  EXPECT_GT(counts[0], 200);
  EXPECT_GT(counts[1], 200);
  // The highlights' peaks are in view (the half vector leans a little out of the horizontal
  // normals' plane: 0.8 of the strength).
  EXPECT_GT(peak[0], 0.8 * opt.gain * sc.light.diffuse * sc.print_gloss.strength);
  EXPECT_GT(peak[1], 0.8 * opt.gain * sc.light.diffuse * sc.metal_gloss.strength);
  // Without gloss the frame is the matte one exactly.
  sc.print_gloss = sc.metal_gloss = {};
  ASSERT_EQ(r.renderRadiance(sc, cam, wMc, opt, matte), RenderStatus::Ok);
  RenderScene plain = flatScene(place);
  plain.target = spec;
  plain.light = sc.light;
  cv::Mat again;
  ASSERT_EQ(r.renderRadiance(plain, cam, wMc, opt, again), RenderStatus::Ok);
  EXPECT_EQ(cv::countNonZero(matte != again), 0);
}

}  // namespace
}  // namespace visgrasp
