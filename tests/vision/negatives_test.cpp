// No false detection on real camera images without the target: Debian's visp-images-data (real
// image sequences and a video from ViSP).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "vision/detector.h"

namespace visgrasp {
namespace {

namespace fs = std::filesystem;
const fs::path kVisp = "/usr/share/visp-images-data/ViSP-images";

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
