// The detector on the second outside set: the printed sheet (`visgrasp-cli target`, rasterised)
// wrapped on a cylinder and composited onto real photographs by scripts/render-second-set, code
// that is no part of the project's renderer (clean, noise, JPEG 70, blur, uneven light,
// highlights, lens distortion k1 = -0.2; its own camera). Its committed subset
// (tests/data/second_set, chosen by rule by scripts/make-dev-subset) is scored against the
// geometry's ground truth by the outside sets' one scorer (outside_set.h).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "config/models.h"
#include "outside_set.h"
#include "sim/target_truth.h"
#include "visgrasp_paths.h"
#include "visgrasp_test_paths.h"

namespace visgrasp {
namespace {

namespace fs = std::filesystem;

// What the detector does on the subset (docs/vision.md: far 17/18, near 9/12, corner error
// median 0.48 px, p90 1.47 px), pinned with a tolerance (one image fewer per kind, errors 25 %
// higher).
constexpr int kFarDetected = 16, kNearDetected = 8;
constexpr double kMedianError = 0.60, kP90Error = 1.84;

TEST(SecondSet, DetectsTheTargetAgainstGroundTruth) {
  outside::expectSubsetHolds("second set subset", fs::path(VISGRASP_TEST_DATA_DIR) / "second_set",
                             kFarDetected, kNearDetected, kMedianError, kP90Error);
}

// The set's truth is the project's geometry too: for every image's camera pose (recorded in
// truth.json in the target frame) the simulator's ground truth (sim/target_truth.h, a separate
// implementation of docs/target.md's corner definition) gives the same undistorted corners and
// depths, for every ID.
TEST(SecondSet, TruthAgreesWithTheProjectsGeometry) {
  const fs::path dir = fs::path(VISGRASP_TEST_DATA_DIR) / "second_set";
  const TargetFamily family =
      loadTargetFamily(std::string(VISGRASP_RESOURCE_DIR) + "/targets/family.yaml");
  ParamSet p;
  p.loadFile((dir / "camera.yaml").string(), {"camera."});
  const CameraModel cam = CameraModel::fromParams(p);
  cv::FileStorage fs((dir / "truth.json").string(), cv::FileStorage::READ);
  double worst_px = 0, worst_z = 0;
  int n = 0;
  for (const cv::FileNode& r : fs["images"]) {
    const TargetSpec* spec = family.find(static_cast<int>(r["tid"]));
    ASSERT_NE(spec, nullptr);
    Pose wMc;
    for (int i = 0; i < 3; ++i) {
      wMc.t(i) = r["camera_center"][i];
      for (int j = 0; j < 3; ++j) wMc.R(i, j) = r["camera_rotation"][3 * i + j];
    }
    const TargetTruth t = targetTruth(*spec, TargetPlacement{}, wMc, cam);
    ASSERT_TRUE(t.valid);
    EXPECT_NEAR(t.distance, static_cast<double>(r["distance"]), 1e-9);
    for (const std::string box : {"far", "near"}) {
      const CornerSet& c = box == "far" ? t.far : t.near;
      const cv::FileNode b = r[box];
      for (const auto& [name, tp] : {std::pair<const char*, const TruthPoint*>{"tl", &c.tl},
                                     {"tr", &c.tr},
                                     {"bl", &c.bl},
                                     {"br", &c.br}}) {
        const cv::Point2d q = outside::point(b[name]["ideal"]);
        worst_px = std::max({worst_px, std::abs(q.x - tp->px.x()), std::abs(q.y - tp->px.y())});
        worst_z = std::max(worst_z, std::abs(static_cast<double>(b[name]["z"]) - tp->depth));
      }
    }
    ++n;
  }
  std::printf(
      "second set truth against sim/target_truth: %d images, largest corner difference "
      "%.2g px, depth %.2g m\n",
      n, worst_px, worst_z);
  EXPECT_GE(n, 30);
  EXPECT_LT(worst_px, 1e-6);
  EXPECT_LT(worst_z, 1e-9);
}

// A whole outside set (either: its folder in VISGRASP_OUTSIDE_SET), the headline and the table of
// docs/vision.md: vision_tests --gtest_also_run_disabled_tests --gtest_filter='*ScoreFolder'.
TEST(OutsideSet, DISABLED_ScoreFolder) {
  const char* dir = std::getenv("VISGRASP_OUTSIDE_SET");
  ASSERT_NE(dir, nullptr) << "set VISGRASP_OUTSIDE_SET to the set's folder";
  outside::SetScore s;
  std::string error;
  ASSERT_TRUE(outside::scoreSet(dir, &s, &error)) << error;
  outside::printHeadline(dir, s);
  outside::printTable(s);
  std::printf("\nmissed:");
  for (const std::string& f : s.missed) std::printf(" %s", f.c_str());
  std::printf("\nfalse positives:");
  for (const std::string& f : s.false_pos_files) std::printf(" %s", f.c_str());
  std::printf("\n");
}

}  // namespace
}  // namespace visgrasp
