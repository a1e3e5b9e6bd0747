// The detector on crafted bad input and on frames rendered by the simulator (exact ground truth):
// detection rate per distance, corner error, depth error (thesis tables 3.1, 3.2), IDs, modes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

#include "sim/batch.h"
#include "visgrasp_test_paths.h"
#include "vision/detector.h"
#include "vision_fixture.h"

namespace visgrasp {
namespace {

using vision::Detection;
using vision::Detector;
using vision::DetectorConfig;
namespace fs = std::filesystem;

double median(std::vector<double> v) {
  if (v.empty()) return 1e9;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
// The share of v above `limit`.
double shareAbove(const std::vector<double>& v, double limit) {
  if (v.empty()) return 1;
  return double(std::count_if(v.begin(), v.end(), [&](double x) { return x > limit; })) /
         double(v.size());
}

TEST(Detector, BadInputIsReportedNotThrown) {
  Detector det;
  const cv::Mat empty;
  EXPECT_EQ(det.detect(empty).status, vision::DetectStatus::BadInput);
  EXPECT_NE(det.detect(empty).message.find("empty"), std::string::npos);
  const cv::Mat colour(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  const Detection c = det.detect(colour);
  EXPECT_EQ(c.status, vision::DetectStatus::BadInput);
  EXPECT_NE(c.message.find("CV_8UC1"), std::string::npos) << c.message;
  const cv::Mat wide(480, 640, CV_16UC1, cv::Scalar(1000));
  EXPECT_EQ(det.detect(wide).status, vision::DetectStatus::BadInput);
  const cv::Mat tiny(8, 8, CV_8UC1, cv::Scalar(0));
  const Detection t = det.detect(tiny);
  EXPECT_EQ(t.status, vision::DetectStatus::BadInput);
  EXPECT_NE(t.message.find("too small"), std::string::npos);
  for (int v : {0, 255, 128}) {
    const cv::Mat flat(480, 640, CV_8UC1, cv::Scalar(v));
    const Detection d = det.detect(flat);
    EXPECT_EQ(d.status, vision::DetectStatus::Ok);
    EXPECT_FALSE(d.found) << "flat image " << v;
  }
  cv::Mat noise(480, 640, CV_8UC1);
  cv::randu(noise, 0, 256);
  EXPECT_FALSE(det.detect(noise).found);
  // Smallest accepted size, and a non-contiguous view, do not crash.
  const cv::Mat small(16, 16, CV_8UC1, cv::Scalar(40));
  EXPECT_EQ(det.detect(small).status, vision::DetectStatus::Ok);
  cv::Mat big(480, 700, CV_8UC1, cv::Scalar(200));
  EXPECT_EQ(det.detect(big(cv::Rect(30, 0, 640, 480))).status, vision::DetectStatus::Ok);
}

// Renders `frames` random views at each distance and collects rate, corner error and depth error.
struct SweepResult {
  int seen = 0, found = 0, wrong_id = 0;
  std::vector<double> corner_err, depth_err;
};
SweepResult sweep(const ParamSet& params, const TargetSpec& spec, double d, bool near, int frames,
                  std::mt19937& rng, const DetectorConfig& cfg = {}) {
  Detector det(cfg);
  SweepResult r;
  for (int i = 0; i < frames; ++i) {
    const test::Shot s = test::randomShot(params, spec, d, near, rng);
    EXPECT_EQ(s.status, RenderStatus::Ok) << renderStatusText(s.status);
    const CornerSet& truth = near ? s.truth.near : s.truth.far;
    if (!truth.allVisible()) continue;
    ++r.seen;
    const Detection out = det.detect(s.image);
    const vision::Features& f = near ? out.near : out.far;
    if (!f.found) continue;
    if (f.id != spec.id) {
      ++r.wrong_id;
      continue;
    }
    ++r.found;
    r.corner_err.push_back(std::hypot(f.tl.x - truth.tl.px.x(), f.tl.y - truth.tl.px.y()));
    r.corner_err.push_back(std::hypot(f.br.x - truth.br.px.x(), f.br.y - truth.br.px.y()));
    const double z = 0.5 * (truth.tl.depth + truth.br.depth);
    r.depth_err.push_back(std::abs(f.depth - z) / z);
  }
  return r;
}

// Sweeps the default target over `distances` (`frames` views each), prints the figures per
// distance and overall, and checks at each distance: no wrong ID, at least min_rate(d) found,
// median corner error at most 0.5 px. Returns every distance merged.
SweepResult sweepDistances(const char* label, std::initializer_list<double> distances, bool near,
                           int frames, std::mt19937& rng, double (*min_rate)(double)) {
  const ParamSet p;
  SweepResult all;
  for (double d : distances) {
    const SweepResult r = sweep(p, defaultTargetSpec(), d, near, frames, rng);
    std::printf(
        "%-4s d=%.2f m: found %d/%d, wrong id %d, median corner err %.2f px, median "
        "depth err %.2f %%\n",
        label, d, r.found, r.seen, r.wrong_id, median(r.corner_err), 100 * median(r.depth_err));
    EXPECT_EQ(r.wrong_id, 0) << label << " d " << d;
    EXPECT_GE(r.found, min_rate(d) * r.seen) << label << " d " << d;
    EXPECT_LE(median(r.corner_err), 0.5) << label << " d " << d;
    all.seen += r.seen, all.found += r.found, all.wrong_id += r.wrong_id;
    all.corner_err.insert(all.corner_err.end(), r.corner_err.begin(), r.corner_err.end());
    all.depth_err.insert(all.depth_err.end(), r.depth_err.begin(), r.depth_err.end());
  }
  std::printf(
      "%s overall: %d/%d = %.1f %%, median corner err %.2f px (%.1f %% over 1 px, %.1f %% over "
      "2 px), median depth err %.2f %%\n",
      label, all.found, all.seen, 100.0 * all.found / all.seen, median(all.corner_err),
      100 * shareAbove(all.corner_err, 1), 100 * shareAbove(all.corner_err, 2),
      100 * median(all.depth_err));
  return all;
}

// Far features 0.25..2.0 m (thesis: 0.8..1.0 m at most), anywhere in view, any side, default
// light and noise: the figures (>= 99 % found, median corner error <= 0.5 px), and the
// depth error within the thesis's table 3.1.
TEST(DetectorRendered, FarFeaturesFrom25cmTo2m) {
  std::mt19937 rng(11);
  const SweepResult r = sweepDistances("far", {0.25, 0.35, 0.5, 0.8, 1.2, 1.6, 2.0}, false, 40, rng,
                                       [](double) { return 0.95; });
  EXPECT_GE(r.seen, 250);
  EXPECT_GE(r.found, 0.99 * r.seen);
  EXPECT_LE(median(r.corner_err), 0.5);
  EXPECT_LE(shareAbove(r.corner_err, 2), 0.01);  // the tail: measured 0.5 %
  EXPECT_LE(median(r.depth_err), 0.014);         // thesis table 3.1: 1.4..9.9 %
}

// Near features 0.10..0.45 m. The median corner error meets the 0.5 px; the rate is held
// at the measured level (97.5 % overall, 92.5 % at 0.10 m: the 99 % is not met, see
// docs/vision.md, limits). The tail of the corner error is held too: a corner whose edge could
// not be tracked keeps its template position, 2-5 px off (measured 3.6 % of corners over 2 px;
// 8.5 % before session 5, when one such corner also threw away the other's refined position).
TEST(DetectorRendered, NearFeaturesFrom10cmTo45cm) {
  std::mt19937 rng(12);
  const SweepResult r = sweepDistances("near", {0.10, 0.15, 0.2, 0.3, 0.45}, true, 40, rng,
                                       [](double d) { return d < 0.12 ? 0.85 : 0.9; });
  EXPECT_GE(r.seen, 180);
  EXPECT_GE(r.found, 0.95 * r.seen);
  EXPECT_LE(median(r.corner_err), 0.5);
  EXPECT_LE(shareAbove(r.corner_err, 2), 0.05);
  EXPECT_LE(median(r.depth_err), 0.003);  // thesis table 3.2: 0.3..7.9 %
}

// Every member of the family is read as itself, far and near, from random sides.
TEST(DetectorRendered, TellsTheFamilyApart) {
  ParamSet p;
  std::mt19937 rng(13);
  for (const TargetSpec& spec : defaultTargetFamily().targets) {
    const SweepResult far = sweep(p, spec, 0.6, false, 6, rng);
    EXPECT_EQ(far.wrong_id, 0) << "far id " << spec.id;
    EXPECT_GE(far.found, far.seen - 1) << "far id " << spec.id;
    const SweepResult near = sweep(p, spec, 0.3, true, 6, rng);
    EXPECT_EQ(near.wrong_id, 0) << "near id " << spec.id;
    EXPECT_GE(near.found, near.seen - 2) << "near id " << spec.id;
  }
}

// Servoing to one ID ignores the others.
TEST(DetectorRendered, TargetIdSelectsOneTarget) {
  ParamSet p;
  std::mt19937 rng(14);
  const auto fam = defaultTargetFamily();
  const test::Shot s = test::renderShot(p, fam.targets[1], 0.5, 0.0, 0.0, 0.3, 0.0, rng);
  DetectorConfig cfg;
  cfg.target_id = 1;
  EXPECT_TRUE(Detector(cfg).detect(s.image).far.found);
  cfg.target_id = 2;
  EXPECT_FALSE(Detector(cfg).detect(s.image).far.found);
}

// Uneven light: a strong side light and a dim ambient (the thesis's threshold trouble).
TEST(DetectorRendered, SurvivesUnevenLight) {
  ParamSet p;
  // Side light, dim ambient: the can's far side at about a third of its lit side. (Harsher:
  // ambient 0.15, diffuse 1.2 from 80 deg finds 1 of 29 -- see docs/vision.md, limits.)
  p.set("render.light_ambient", 0.3);
  p.set("render.light_diffuse", 0.9);
  p.set("render.light_azimuth", 1.0);
  p.set("render.noise_sigma", 4.0);
  std::mt19937 rng(15);
  int seen = 0, found = 0;
  for (double d : {0.4, 0.8, 1.2}) {
    const SweepResult r = sweep(p, defaultTargetSpec(), d, false, 10, rng);
    seen += r.seen, found += r.found;
  }
  std::printf("uneven light: %d/%d\n", found, seen);
  // (23 of 30 since the side check lets the bands of one colour run past the silhouette, which
  // holds far detection on textured backgrounds; 24 before.)
  EXPECT_GE(found, 0.75 * seen);
}

// The looks of the outside set's conditions, rendered with ground truth: floor and wall
// photographed (visp-images-data, a different pair per distance), highlights on the can (a
// glossy print and aluminium, the light behind the camera), and uneven light (a grazing side
// light, ambient a tenth: the can's far side at about a tenth of its lit side); every target
// ID (one per distance, in turn). Prints found / seen, wrong IDs and the corner error per
// condition and distance, and holds each condition at the measured level (the floors in
// LooksFloor below, from the figures in their comments).
struct LooksFloor {
  const char* name;
  double far_rate, near_rate, far_median_px, near_median_px;
  int far_wrong = 0, near_wrong = 0;  // wrong IDs allowed (the goal is none)
};
SweepResult sweepLooks(const LooksFloor& floor, void (*look)(ParamSet&)) {
  const std::vector<std::string>& photos = lookPhotos();
  const auto family = defaultTargetFamily();
  std::mt19937 rng(21);
  SweepResult all[2];
  int k = 0;
  for (const bool near : {false, true}) {
    const std::vector<double> distances = near ? std::vector<double>{0.12, 0.2, 0.3, 0.45}
                                               : std::vector<double>{0.3, 0.5, 0.8, 1.2, 1.8};
    for (double d : distances) {
      ParamSet p;
      p.setFromText("render.floor_texture", photos[size_t(k) % photos.size()], "test");
      p.setFromText("render.wall_texture", photos[size_t(k + 5) % photos.size()], "test");
      p.set("render.floor_texture_width", 1.5);
      p.set("render.wall_texture_width", 2.5);
      look(p);
      const TargetSpec& spec = family.targets[size_t(k++) % family.targets.size()];
      const SweepResult r = sweep(p, spec, d, near, 8, rng);
      std::printf("%-9s %s d=%.2f m id %d: found %d/%d, wrong id %d, median corner err %.2f px\n",
                  floor.name, near ? "near" : "far ", d, spec.id, r.found, r.seen, r.wrong_id,
                  median(r.corner_err));
      SweepResult& a = all[near];
      a.seen += r.seen, a.found += r.found, a.wrong_id += r.wrong_id;
      a.corner_err.insert(a.corner_err.end(), r.corner_err.begin(), r.corner_err.end());
    }
  }
  for (const bool near : {false, true}) {
    const SweepResult& a = all[near];
    std::printf("%-9s %s overall: found %d/%d = %.1f %%, wrong id %d, corner err median %.2f px, "
                "%.1f %% over 2 px\n",
                floor.name, near ? "near" : "far ", a.found, a.seen, 100.0 * a.found / a.seen,
                a.wrong_id, median(a.corner_err), 100 * shareAbove(a.corner_err, 2));
    EXPECT_GE(a.seen, near ? 28 : 36) << floor.name;
    EXPECT_LE(a.wrong_id, near ? floor.near_wrong : floor.far_wrong)
        << floor.name << (near ? " near" : " far");
    EXPECT_GE(a.found, (near ? floor.near_rate : floor.far_rate) * a.seen)
        << floor.name << (near ? " near" : " far");
    EXPECT_LE(median(a.corner_err), near ? floor.near_median_px : floor.far_median_px)
        << floor.name << (near ? " near" : " far");
  }
  return all[0];
}

TEST(DetectorLooks, PhotoBackgrounds) {
  ASSERT_FALSE(lookPhotos().empty()) << "visp-images-data is not installed (scripts/install-deps)";
  // Measured: far 40/40, corner error median 0.08 px; near 31/32 (a miss at 0.12 m), 0.09 px.
  sweepLooks({"photos", 0.95, 0.9, 0.3, 0.3}, [](ParamSet&) {});
}

TEST(DetectorLooks, HighlightsOnTheCan) {
  ASSERT_FALSE(lookPhotos().empty()) << "visp-images-data is not installed (scripts/install-deps)";
  // Measured: far 40/40 (39/40 before the second look for the far pattern beside a found bar;
  // a wrong ID at 0.5 m before the far stripe test), 0.12 px; near 31/32, 0.09 px.
  sweepLooks({"highlight", 0.9, 0.9, 0.3, 0.3, 0, 0}, [](ParamSet& p) {
    p.set("render.light_azimuth", 0.2);  // behind the camera, a little to the right
    p.set("render.light_elevation", 0.25);
    p.set("render.gloss_metal", 1.0);
    p.set("render.gloss_print", 0.25);
  });
}

void sideLight(ParamSet& p) {
  p.set("render.light_azimuth", 1.0);  // from the front right, low
  p.set("render.light_elevation", 0.3);
  p.set("render.light_ambient", 0.15);
  p.set("render.light_diffuse", 0.85);
}

TEST(DetectorLooks, UnevenLight) {
  ASSERT_FALSE(lookPhotos().empty()) << "visp-images-data is not installed (scripts/install-deps)";
  // Measured: far 31/40 (0.3 m: 1/8, 0.5 m: 6/8, 0.8 m, 1.2 m and 1.8 m: 8/8; 28/40 before the
  // second look for the far pattern beside a found bar), corner error median 0.19 px, 5 % of
  // corners over 2 px (before each column's valleys were the second look's last threshold:
  // 18/40, 8 %; before each pixel's column: 14/40, 11 %; before the second look: 5/40, 1.40 px,
  // 30 %; before the shadowed side's silhouette was followed along the black bands the boxes
  // up to 0.8 m were 11-38 px off at that side); near 11/32, no wrong ID, 0.09 px (10/32 with
  // 7 wrong IDs, 0.2 m ID 2: 2, 0.3 m ID 3: 5, before a bar needed both silhouettes: each
  // wrong one had its shaded limb unseen). The detector's weakest condition, as on the outside
  // set; the goal is the photos' figures.
  sweepLooks({"uneven", 0.7, 0.3, 0.5, 0.5, 0, 0}, sideLight);
}

// The same far views (10 per distance, from `seed`) for the first look alone (`without`) and
// with the second (`with`), printed per distance.
void sweepBothLooks(const char* label, const ParamSet& p, std::initializer_list<double> distances,
                    unsigned seed, SweepResult& with, SweepResult& without) {
  DetectorConfig first_only;
  first_only.second_look = false;
  for (double d : distances) {
    std::mt19937 a(seed), b(seed);  // the same views
    const SweepResult r0 = sweep(p, defaultTargetSpec(), d, false, 10, a, first_only);
    const SweepResult r1 = sweep(p, defaultTargetSpec(), d, false, 10, b);
    std::printf("%s far d=%.2f m: first look %d/%d, with the second %d/%d (%.2f px)\n", label, d,
                r0.found, r0.seen, r1.found, r1.seen, median(r1.corner_err));
    without.seen += r0.seen, without.found += r0.found;
    with.seen += r1.seen, with.found += r1.found, with.wrong_id += r1.wrong_id;
    with.corner_err.insert(with.corner_err.end(), r1.corner_err.begin(), r1.corner_err.end());
  }
}

// The second look (vision.second_look) on the same side-lit views as without it: the far
// pattern found where the first look's 3x3-tile thresholds, lifted by the lit half, turned the
// shaded half's white black; no wrong ID, corners as precise. Measured: 3 -> 28 of 30 (14 before
// each column's valleys were its last threshold; 10 with the tiles' columns alone, before each
// pixel's own column and half the contrast).
TEST(DetectorLooks, SecondLookFindsTheSideLitCan) {
  const std::vector<std::string>& photos = lookPhotos();
  ASSERT_FALSE(photos.empty()) << "visp-images-data is not installed (scripts/install-deps)";
  ParamSet p;
  p.setFromText("render.floor_texture", photos[0], "test");
  p.setFromText("render.wall_texture", photos[photos.size() / 2], "test");
  sideLight(p);
  SweepResult with, without;
  sweepBothLooks("side light", p, {0.5, 0.8, 1.2}, 33, with, without);
  ASSERT_EQ(with.seen, without.seen);
  EXPECT_GE(with.found, without.found + 2 * with.seen / 3);
  EXPECT_EQ(with.wrong_id, 0);
  EXPECT_LE(median(with.corner_err), 0.5);
}

// Lit from behind (the light over the can's far side, as a window behind it), the can's face is
// in the ambient light: its white darker than its lid and the wall beside it, so every window's
// min/max midpoint next to the lid or the wall turns that white black. The second look's last
// threshold, each column's valleys, reads it. Measured: first look 30 of 40, with the second
// 37 of 40, no wrong ID (without the valleys the second look adds none: 30).
TEST(DetectorLooks, SecondLookFindsTheBackLitCan) {
  const std::vector<std::string>& photos = lookPhotos();
  ASSERT_FALSE(photos.empty()) << "visp-images-data is not installed (scripts/install-deps)";
  ParamSet p;
  p.setFromText("render.floor_texture", photos[photos.size() - 3], "test");
  p.setFromText("render.wall_texture", photos[photos.size() / 2 - 1], "test");
  p.set("render.light_azimuth", -2.5);  // from behind the can, to its left, high
  p.set("render.light_elevation", 1.1);
  p.set("render.light_ambient", 0.28);
  p.set("render.light_diffuse", 0.72);
  p.set("render.gloss_metal", 0.5);
  p.set("render.gloss_print", 0.1);
  SweepResult with, without;
  sweepBothLooks("back light", p, {0.5, 0.9, 1.4, 2.0}, 41, with, without);
  ASSERT_EQ(with.seen, without.seen);
  std::printf("back light far: first look %d/%d, with the second %d/%d (%.2f px)\n",
              without.found, without.seen, with.found, with.seen, median(with.corner_err));
  EXPECT_GE(with.found, without.found + with.seen / 8);
  EXPECT_EQ(with.wrong_id, 0);
  EXPECT_LE(median(with.corner_err), 0.5);
}

// Up close a background as dark as the bar beside the can (a wall in shadow) reads as the bar
// too: its columns carried the bar past the limb, and the stripe count taken between the wrong
// ends read the 12-stripe can as another ID. With the far features in the same frame the bar is
// looked for between their sides. Measured: 10 of 10 views found, all ID 0, median corner error
// 0.03 px (before: none of the 10).
TEST(DetectorRendered, NearBarBesideADarkWallEndsAtTheCansSide) {
  ParamSet p;
  std::mt19937 rng(62);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const TargetSpec spec = defaultTargetSpec();
  Detector det(DetectorConfig{});  // the whole family: a wrong count reads as another ID
  int seen = 0, found = 0, wrong = 0;
  std::vector<double> err;
  for (int i = 0; i < 10; ++i) {
    test::Shot s = test::renderShot(p, spec, 0.2, 0.05 * U(rng), 0.0, M_PI * U(rng), 0.0, rng);
    const CornerSet& n = s.truth.near;
    if (!n.allVisible() || !s.truth.far.allVisible()) continue;
    ++seen;
    // The wall beside the can's left side, as dark as the bar, over the bar's rows (from a
    // little above it: the bar's columns continue into the wall's).
    cv::Mat img = s.image;
    double black = 0;
    cv::minMaxLoc(img(cv::Rect(cv::Point(int(n.tl.px.x()) + 4, int(n.tl.px.y()) + 4),
                               cv::Point(int(n.br.px.x()) - 4, int(n.br.px.y()) - 4))),
                  &black);
    const int x1 = int(std::min(n.tl.px.x(), n.bl.px.x())) - 3;
    const int y0 = std::max(0, int(n.tl.px.y()) - 8);
    const int y1 = std::min(img.rows, int(n.bl.px.y()) + 2);
    img(cv::Rect(0, y0, x1, y1 - y0)).setTo(black);
    const Detection out = det.detect(img);
    if (!out.near.found) continue;
    if (out.near.id != spec.id) {
      ++wrong;
      continue;
    }
    ++found;
    err.push_back(std::hypot(out.near.tl.x - n.tl.px.x(), out.near.tl.y - n.tl.px.y()));
    err.push_back(std::hypot(out.near.br.x - n.br.px.x(), out.near.br.y - n.br.px.y()));
  }
  std::printf("near beside a dark wall: %d/%d found, %d wrong IDs, median corner err %.2f px\n",
              found, seen, wrong, median(err));
  ASSERT_GE(seen, 8);
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(found, seen - 1);
  EXPECT_LE(median(err), 0.5);
}

// The batch's frames at the grasp pose (tests/data/grasp_pose): a wall or the can's shadow beside
// the can, lighter than the bar's black but binarised black with it, continued the bar past the
// limb (run 13: the bar 5-10 px too wide, or refused by the far box's sides; run 95, the far
// pattern cut by the image's top: not found). The bar ends where its margins' grey steps onto
// the print's black (trimNearEnds): each found, ID 0 with the whole family, corners within
// 1.5 px of the simulator's truth.
TEST(DetectorRendered, NearBarEndsAtTheLimbBesideAWallOrAShadowAtTheGraspPose) {
  const fs::path dir = fs::path(VISGRASP_TEST_DATA_DIR) / "grasp_pose";
  std::ifstream csv(dir / "truth.csv");
  ASSERT_TRUE(csv) << dir / "truth.csv";
  std::string line;
  std::getline(csv, line);  // header
  Detector det(DetectorConfig{});
  int frames = 0;
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    std::string file, cell;
    std::getline(row, file, ',');
    double t[4];
    for (double& v : t) {
      std::getline(row, cell, ',');
      v = std::stod(cell);
    }
    const cv::Mat img = cv::imread((dir / file).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(img.empty()) << file;
    ++frames;
    const Detection out = det.detect(img);
    ASSERT_TRUE(out.near.found) << file;
    EXPECT_EQ(out.near.id, 0) << file;
    const double e_tl = std::hypot(out.near.tl.x - t[0], out.near.tl.y - t[1]);
    const double e_br = std::hypot(out.near.br.x - t[2], out.near.br.y - t[3]);
    std::printf("%s: near corner errors %.2f px (top left), %.2f px (bottom right)\n",
                file.c_str(), e_tl, e_br);
    EXPECT_LE(e_tl, 1.5) << file;
    EXPECT_LE(e_br, 1.5) << file;
  }
  EXPECT_EQ(frames, 4);
}

// Thesis mode: 160x120 processing, as the thesis's DSP; coordinates still in input pixels.
TEST(DetectorRendered, ThesisModeWorksAtThesisRange) {
  ParamSet p;
  std::mt19937 rng(16);
  DetectorConfig cfg;
  cfg.mode = vision::Mode::Thesis;
  int seen = 0, found = 0;
  std::vector<double> err;
  for (double d : {0.3, 0.5, 0.7}) {
    const SweepResult r = sweep(p, defaultTargetSpec(), d, false, 10, rng, cfg);
    seen += r.seen, found += r.found;
    err.insert(err.end(), r.corner_err.begin(), r.corner_err.end());
  }
  std::printf("thesis mode 0.3-0.7 m: %d/%d, median corner err %.2f px (640x480 px)\n", found, seen,
              median(err));
  EXPECT_GE(found, 0.6 * seen);
  EXPECT_LE(median(err), 4.0);  // one 160x120 pixel is 4 input pixels
}

// Calibration (3.4, 3.5) from one rendered view at a known distance recovers lx, ly.
TEST(DetectorRendered, CalibrationFromOneView) {
  ParamSet p;
  std::mt19937 rng(17);
  const TargetSpec spec = defaultTargetSpec();
  const CameraModel cam = CameraModel::fromParams(p);
  for (double d : {0.4, 0.7}) {
    const test::Shot s = test::renderShot(p, spec, d, 0.0, 0.0, 1.0, 0.0, rng);
    const Detection out = Detector().detect(s.image);
    ASSERT_TRUE(out.far.found) << d;
    double lx = 0, ly = 0;
    ASSERT_TRUE(vision::calibrateFromView(out.far, spec, d, &lx, &ly));
    EXPECT_NEAR(lx / cam.lx, 1.0, 0.02) << d;
    EXPECT_NEAR(ly / cam.ly, 1.0, 0.02) << d;
  }
}

// Depth (3.2) by both models against the exact geometry of a centred can.
TEST(Detector, SilhouetteDepthModels) {
  const double R = 0.035, lx = 580, cx = 319.5;
  for (double d : {0.15, 0.5, 2.0}) {
    const double half = lx * R / std::sqrt(d * d - R * R);
    const auto c =
        vision::silhouetteDepth(cx - half, cx + half, R, lx, cx, vision::DepthModel::Cylinder);
    EXPECT_NEAR(c.axis, d, 1e-9);
    const auto t =
        vision::silhouetteDepth(cx - half, cx + half, R, lx, cx, vision::DepthModel::Thesis);
    EXPECT_NEAR(t.left, std::sqrt(d * d - R * R), 1e-9);  // x' = x d / d' with x d = lx D
  }
  EXPECT_EQ(vision::silhouetteDepth(10, 5, R, lx, cx, vision::DepthModel::Cylinder).axis, 0.0);
}

}  // namespace
}  // namespace visgrasp
