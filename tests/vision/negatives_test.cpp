// No false detection on real images without the target: Debian's visp-images-data (real image
// sequences and a video from ViSP) and opencv-doc (photos, diagrams, screenshots and videos of
// OpenCV's documentation), and the diagrams and screenshots of opencv-doc that read as the code
// (committed in tests/data/real_negatives; OpenCV's documentation is Apache-2.0 / BSD-3-Clause).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <set>

#include "visgrasp_test_paths.h"
#include "vision/detector.h"

namespace visgrasp {
namespace {

namespace fs = std::filesystem;
const fs::path kVisp = "/usr/share/visp-images-data/ViSP-images";
const fs::path kOpenCVDoc = "/usr/share/doc/opencv-doc";

// The detection `visgrasp-cli detect FILE` reports (without --camera): the image in grey as the
// CLI converts it, the default camera centred on the image and its focal length scaled to its
// width.
vision::Detection detectAsTheCli(vision::Detector& det, const cv::Mat& image) {
  cv::Mat grey;
  vision::toGrey8(image, grey);
  vision::DetectorConfig c;
  c.camera = vision::centredOn(c.camera, grey.cols, grey.rows);
  det.setConfig(c);
  return det.detect(grey);
}

// opencv-doc's diagrams and screenshots that read as the code and were reported as targets
// (far: solid black bands of a diagram's boxes and cells, whose V3 shows no stripes' white; near:
// text, a histogram's bars and a grid line between black cells, whose stripes are no white paper
// inside black margins between white bands): each still reads as the code (a candidate formed),
// and none is reported.
TEST(RealNegatives, DiagramsAndScreenshotsThatReadAsTheCode) {
  const fs::path dir = fs::path(VISGRASP_TEST_DATA_DIR) / "real_negatives";
  const char* files[] = {"opencv-doc-fast_speedtest.jpg",
                         "opencv-doc-gradients.jpg",
                         "opencv-doc-haarfeatures.png",
                         "opencv-doc-hitmiss_output.png",
                         "opencv-doc-MatBasicContainerOut1.png",
                         "opencv-doc-bitsextraction1.png",
                         "opencv-doc-Histogram_Equalization_Equalized_Histogram.jpg"};
  vision::Detector det;
  for (const char* f : files) {
    const cv::Mat img = cv::imread((dir / f).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(img.empty()) << f;
    const vision::Detection d = detectAsTheCli(det, img);
    EXPECT_GE(std::max(d.far_stage, d.near_stage), vision::Stage::Cluster) << f;
    EXPECT_FALSE(d.far.found) << f;
    EXPECT_FALSE(d.near.found) << f;
  }
}

// Every image and video frame of opencv-doc, as `scripts/count-detections` and `visgrasp-cli
// detect VIDEO` see them (docs/vision.md).
TEST(RealNegatives, NoDetectionOnOpenCVDoc) {
  if (!fs::exists(kOpenCVDoc))
    GTEST_SKIP() << "Debian package opencv-doc not installed (" << kOpenCVDoc
                 << " missing): apt-get install opencv-doc";
  const std::set<std::string> images = {".png", ".jpg", ".jpeg", ".pgm", ".ppm",
                                        ".pnm", ".bmp", ".tif",  ".tiff"};
  vision::Detector det;
  int frames = 0;
  std::vector<std::string> false_hits;
  for (const auto& e : fs::recursive_directory_iterator(kOpenCVDoc)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (images.count(ext)) {
      const cv::Mat img = cv::imread(e.path().string(), cv::IMREAD_UNCHANGED);
      if (img.empty() || img.cols < 16 || img.rows < 16) continue;
      ++frames;
      if (detectAsTheCli(det, img).found) false_hits.push_back(e.path().string());
    } else if (ext == ".avi") {
      cv::VideoCapture cap(e.path().string());
      cv::Mat img;
      for (int n = 0; cap.isOpened() && cap.read(img); ++n) {
        ++frames;
        if (detectAsTheCli(det, img).found)
          false_hits.push_back(e.path().string() + " frame " + std::to_string(n));
      }
    }
  }
  std::printf("opencv-doc: %d images and video frames, %zu false detections\n", frames,
              false_hits.size());
  for (const auto& f : false_hits) std::printf("  false detection: %s\n", f.c_str());
  EXPECT_GT(frames, 3000);
  EXPECT_TRUE(false_hits.empty());
}

// Every image of the package (at most `per_folder` per folder, spread over each sequence), grey,
// as given, and resized to 640x480 when larger.
TEST(RealNegatives, NoDetectionOnViSPImages) {
  if (!fs::exists(kVisp))
    GTEST_SKIP() << "Debian package visp-images-data not installed (" << kVisp
                 << " missing): apt-get install visp-images-data";
  std::map<fs::path, std::vector<fs::path>> folders;
  for (const auto& e : fs::recursive_directory_iterator(kVisp)) {
    const auto ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".pgm" || ext == ".ppm" || ext == ".png" || ext == ".jpg"))
      folders[e.path().parent_path()].push_back(e.path());
  }
  vision::Detector det;
  int frames = 0;
  std::vector<std::string> false_hits;
  const size_t per_folder = 60;
  for (auto& [dir, files] : folders) {
    std::sort(files.begin(), files.end());
    const size_t step = std::max<size_t>(1, files.size() / per_folder);
    for (size_t i = 0; i < files.size(); i += step) {
      cv::Mat g = cv::imread(files[i].string(), cv::IMREAD_GRAYSCALE);
      if (g.empty() || g.cols < 16 || g.rows < 16) continue;
      if (g.cols > 640)
        cv::resize(g, g, cv::Size(640, 640 * g.rows / g.cols), 0, 0, cv::INTER_AREA);
      ++frames;
      const vision::Detection d = det.detect(g);
      if (d.found) false_hits.push_back(files[i].string());
    }
  }
  // The video.
  for (const auto& e : fs::directory_iterator(kVisp / "video")) {
    cv::VideoCapture cap(e.path().string());
    if (!cap.isOpened()) continue;
    cv::Mat img, g;
    for (int n = 0; n < 300 && cap.read(img); ++n) {
      cv::cvtColor(img, g, cv::COLOR_BGR2GRAY);
      ++frames;
      if (det.detect(g).found)
        false_hits.push_back(e.path().string() + " frame " + std::to_string(n));
    }
  }
  std::printf("real negatives: %d frames, %zu false detections\n", frames, false_hits.size());
  for (const auto& f : false_hits) std::printf("  false detection: %s\n", f.c_str());
  EXPECT_GT(frames, 300);
  EXPECT_TRUE(false_hits.empty());
}

}  // namespace
}  // namespace visgrasp
