// The detector on images from outside the project: a committed subset (tests/data/vision_dev) of
// an independent renderer's set (POV-Ray: real photographs as floor and wall, a shaded print on
// an aluminium can, noise, JPEG, blur, uneven light, highlights, lens distortion k1 = -0.2) scored
// against its ground truth as docs/vision.md describes, and real photos without the target
// (tests/data/real_negatives, from Debian's visp-images-data).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "config/params.h"
#include "outside_set.h"
#include "visgrasp_test_paths.h"
#include "vision/detector.h"

namespace visgrasp {
namespace {

namespace fs = std::filesystem;
const fs::path kDev = fs::path(VISGRASP_TEST_DATA_DIR) / "vision_dev";

vision::DetectorConfig configFor(const std::string& camera_file) {
  return outside::configFor(kDev / camera_file);
}
using outside::point;
using outside::quantile;

// The figures reached on the subset (far 18/18, near 11/12, corner error median 0.43 px, p90
// 1.88 px; docs/vision.md), with a tolerance: one image fewer, errors 25 % higher.
constexpr int kFarDetected = 17, kNearDetected = 10;
constexpr double kMedianError = 0.54, kP90Error = 2.35;

TEST(DevSet, DetectsTheTargetAgainstGroundTruth) {
  outside::expectSubsetHolds("outside set subset", kDev, kFarDetected, kNearDetected, kMedianError,
                             kP90Error);
}

// An OpenCV calibration file's distortion_coefficients reach the detector: on the set's lens
// distortion images (k1 = -0.2) the reported corners are the undistorted (pinhole) ones and the
// raw ones where the corners are in the image; without the coefficients the reported corners
// are the raw ones, off the pinhole truth by the distortion.
TEST(DevSet, LensDistortionFromAnOpenCVCalibrationFile) {
  const vision::DetectorConfig with = configFor("camera_dist_opencv.yaml");
  EXPECT_DOUBLE_EQ(with.lens.k1, -0.2);
  EXPECT_TRUE(configFor("camera.yaml").lens.none());
  vision::Detector lens(with), pinhole(configFor("camera.yaml"));
  cv::FileStorage fs((kDev / "truth.json").string(), cv::FileStorage::READ);
  std::vector<double> err_lens, err_raw, err_pinhole;
  double moved = 0;  // the largest change of a reported corner that the coefficients make
  for (const cv::FileNode& r : fs["images"]) {
    if (static_cast<std::string>(r["condition"]) != "distortion") continue;
    const std::string kind = r["kind"];
    const cv::Mat g =
        cv::imread((kDev / static_cast<std::string>(r["file"])).string(), cv::IMREAD_GRAYSCALE);
    const vision::Detection a = lens.detect(g), b = pinhole.detect(g);
    const vision::Features& fa = kind == "far" ? a.far : a.near;
    const vision::Features& fb = kind == "far" ? b.far : b.near;
    const cv::FileNode t = r[kind];
    ASSERT_TRUE(fa.found) << static_cast<std::string>(r["file"]);
    err_lens.push_back(cv::norm(fa.tl - point(t["tl"]["ideal"])));
    err_lens.push_back(cv::norm(fa.br - point(t["br"]["ideal"])));
    err_raw.push_back(cv::norm(fa.raw_tl - point(t["tl"]["px"])));
    err_raw.push_back(cv::norm(fa.raw_br - point(t["br"]["px"])));
    if (fb.found) {
      EXPECT_EQ(fb.tl, fb.raw_tl);
      moved = std::max({moved, cv::norm(fa.tl - fb.tl), cv::norm(fa.br - fb.br)});
      err_pinhole.push_back(cv::norm(fb.tl - point(t["tl"]["ideal"])));
      err_pinhole.push_back(cv::norm(fb.br - point(t["br"]["ideal"])));
    }
  }
  ASSERT_GE(err_lens.size(), 4u);
  std::printf(
      "distortion images: undistorted corners median %.2f px max %.2f px, raw median %.2f "
      "px; without the coefficients median %.2f px; corners moved up to %.1f px\n",
      quantile(err_lens, 0.5), quantile(err_lens, 1), quantile(err_raw, 0.5),
      quantile(err_pinhole, 0.5), moved);
  // (The subset's figures, 0.51 px and 1.86 px, with a tolerance: six corners of three images.)
  EXPECT_LE(quantile(err_lens, 0.5), 0.6);
  EXPECT_LE(quantile(err_lens, 1), 2.2);
  EXPECT_LE(quantile(err_raw, 0.5), 0.6);
  EXPECT_LT(quantile(err_lens, 0.5), quantile(err_pinhole, 0.5));
  EXPECT_GT(moved, 1.0);
}

// Depth with the camera's tilt (pitch -15..15 deg, roll -4..4 deg in the set): on the truth's own
// corners the tilt-aware cylinder model gives the true depth (camera z of TL and BR), the
// horizontal-angle model is off; on the detected boxes the tilt does not make it worse.
TEST(DevSet, DepthAccountsForCameraTilt) {
  cv::FileStorage fs((kDev / "truth.json").string(), cv::FileStorage::READ);
  const vision::DetectorConfig base = configFor("camera.yaml");
  std::vector<double> exact, level, det_tilt, det_level;
  for (const cv::FileNode& r : fs["images"]) {
    if (static_cast<int>(r["positive"]) == 0) continue;
    const double pitch = static_cast<double>(r["pitch"]) * CV_PI / 180;
    const double roll = static_cast<double>(r["roll"]) * CV_PI / 180;
    const std::string kind = r["kind"], camera = r["camera_file"];
    for (const std::string box : {"far", "near"}) {
      const cv::FileNode t = r[box];
      if (static_cast<int>(t["in_view"]) == 0) continue;
      const double truth = t["depth"];
      for (const double tilt : {1.0, 0.0}) {
        const vision::PairDepth top =
            vision::silhouetteDepth(point(t["tl"]["ideal"]), point(t["tr"]["ideal"]), 0.035,
                                    base.camera, tilt * pitch, tilt * roll);
        const vision::PairDepth bot =
            vision::silhouetteDepth(point(t["bl"]["ideal"]), point(t["br"]["ideal"]), 0.035,
                                    base.camera, tilt * pitch, tilt * roll);
        (tilt ? exact : level).push_back(100 * std::abs(0.5 * (top.left + bot.right) / truth - 1));
      }
    }
    vision::DetectorConfig cfg = configFor(camera);
    const cv::Mat g =
        cv::imread((kDev / static_cast<std::string>(r["file"])).string(), cv::IMREAD_GRAYSCALE);
    const double truth = r[kind]["depth"];
    for (const double tilt : {1.0, 0.0}) {
      cfg.camera_pitch = tilt * pitch, cfg.camera_roll = tilt * roll;
      const vision::Detection d = vision::detect(g, cfg);
      const vision::Features& f = kind == "far" ? d.far : d.near;
      if (f.found && f.id == static_cast<int>(r["tid"]))
        (tilt ? det_tilt : det_level).push_back(100 * std::abs(f.depth / truth - 1));
    }
  }
  std::printf(
      "depth error on the true corners: tilt-aware median %.3f %% max %.3f %%, level "
      "median %.3f %% max %.3f %%; detected: tilt-aware median %.2f %% max %.2f %%, "
      "level median %.2f %% max %.2f %%\n",
      quantile(exact, 0.5), quantile(exact, 1), quantile(level, 0.5), quantile(level, 1),
      quantile(det_tilt, 0.5), quantile(det_tilt, 1), quantile(det_level, 0.5),
      quantile(det_level, 1));
  EXPECT_LE(quantile(exact, 1), 0.01);
  EXPECT_GT(quantile(level, 1), 0.3);
  ASSERT_EQ(det_tilt.size(), det_level.size());
  // (On detected corners the corner error dominates: over these ~30 images the tilt-aware
  // median may differ from the level one by a tenth of a percent either way.)
  EXPECT_LE(quantile(det_tilt, 0.5), quantile(det_level, 0.5) + 0.15);
}

// A camera file with a key that is not declared is refused, distortion or not.
TEST(DevSet, CameraFileWithAnUnknownKeyIsRefused) {
  const fs::path f = fs::temp_directory_path() / "visgrasp_camera_unknown_key.yaml";
  {
    std::FILE* o = std::fopen(f.string().c_str(), "w");
    std::fputs(
        "%YAML:1.0\n---\ncamera:\n  lx: 580\n  ly: 596\n  cx: 319.5\n  cy: 239.5\n"
        "  width: 640\n  height: 480\n  k1: -0.2\n  k4: 0.1\n",
        o);
    std::fclose(o);
  }
  ParamSet p;
  EXPECT_THROW(p.loadFile(f.string(), {"camera."}), ConfigError);
  fs::remove(f);
}

// Real photos without the target (a few of Debian's visp-images-data: an AprilTag, a calibration
// grid, a textured scene, a painting; three of Debian's opencv-doc that read as far ID 3 before
// the far box had to be a can's: a facade whose window columns miss an edge at one side, two
// whose boxes were skewed; seven opencv-doc diagrams and screenshots that read as the code,
// RealNegatives.DiagramsAndScreenshotsThatReadAsTheCode): no detection.
TEST(DevSet, NoDetectionOnRealPhotos) {
  const fs::path dir = fs::path(VISGRASP_TEST_DATA_DIR) / "real_negatives";
  vision::Detector det;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const cv::Mat g = cv::imread(e.path().string(), cv::IMREAD_GRAYSCALE);
    if (g.empty()) continue;
    ++n;
    const vision::Detection d = det.detect(g);
    EXPECT_FALSE(d.far.found || d.near.found) << e.path();
  }
  EXPECT_GE(n, 15);
}

}  // namespace
}  // namespace visgrasp
