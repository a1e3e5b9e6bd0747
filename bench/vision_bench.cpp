// The whole target detector on one 640x480 frame rendered by the simulator, and on the same
// frames the detectors a user would otherwise pick (AprilTag 3 tag36h11, OpenCV ArUco
// DICT_4X4_50, default settings) and a plain threshold pass. Single thread; report medians.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "config/params.h"
#include "sim/render.h"
#include "sim/target_truth.h"
#include "vision/detector.h"

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}

namespace {

using namespace visgrasp;

// Frames of the default target at 0.3, 0.8 and 1.6 m, slightly off centre (range 0 = nearest).
const cv::Mat& frame(int which) {
  static std::vector<cv::Mat> frames = [] {
    std::vector<cv::Mat> out;
    ParamSet p;
    const CameraModel cam = CameraModel::fromParams(p);
    const TargetSpec spec = defaultTargetSpec();
    Renderer r;
    std::mt19937 rng(3);
    for (double d : {0.3, 0.8, 1.6}) {
      const double x = 0.1 * d, z = d;
      RenderScene scene =
          makeRenderScene(p, spec, x, z, 0.7, spec.can_height - spec.referenceBelowCanTop() + 0.02);
      scene.boxes.clear();
      cv::Mat img;
      r.render(scene, cam, Pose{}, RenderOptions::fromParams(p), rng, img);
      out.push_back(img);
    }
    return out;
  }();
  return frames[which];
}

void BM_VisgraspDetector(benchmark::State& state) {
  const cv::Mat& img = frame(static_cast<int>(state.range(0)));
  vision::Detector det;
  bool found = det.detect(img).far.found;
  for (auto _ : state) benchmark::DoNotOptimize(det.detect(img));
  state.counters["found"] = found;
}
BENCHMARK(BM_VisgraspDetector)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

// The images of an outside set, one frame per iteration in turn: the committed subset of the
// first (tests/data/vision_dev/img: every condition and distance, the negatives too), or the
// whole of a set whose folder is in VISGRASP_OUTSIDE_SET (its img/; docs/vision.md). The median
// and 99th percentile of the per-frame times are the counters.
void BM_VisgraspDetectorOutsideSet(benchmark::State& state) {
  static const std::string dir = [] {
    const char* set = std::getenv("VISGRASP_OUTSIDE_SET");
    return set ? (std::filesystem::path(set) / "img").string() : std::string(VISGRASP_DEV_IMAGES);
  }();
  static const std::vector<cv::Mat> frames = [] {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<cv::Mat> out;
    for (const auto& f : files) {
      cv::Mat g = cv::imread(f.string(), cv::IMREAD_GRAYSCALE);
      if (!g.empty()) out.push_back(g);
    }
    return out;
  }();
  if (frames.empty()) return state.SkipWithError(("no images in " + dir).c_str());
  vision::Detector det;
  std::vector<double> us;
  size_t i = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(det.detect(frames[i++ % frames.size()]));
    us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(us.begin(), us.end());
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
}
BENCHMARK(BM_VisgraspDetectorOutsideSet)->Unit(benchmark::kMicrosecond);

void BM_VisgraspDetectorThesisMode(benchmark::State& state) {
  const cv::Mat& img = frame(static_cast<int>(state.range(0)));
  vision::DetectorConfig cfg;
  cfg.mode = vision::Mode::Thesis;
  vision::Detector det(cfg);
  for (auto _ : state) benchmark::DoNotOptimize(det.detect(img));
}
BENCHMARK(BM_VisgraspDetectorThesisMode)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_AprilTag36h11(benchmark::State& state) {
  const cv::Mat& img = frame(static_cast<int>(state.range(0)));
  apriltag_family_t* tf = tag36h11_create();
  apriltag_detector_t* td = apriltag_detector_create();
  apriltag_detector_add_family(td, tf);
  td->nthreads = 1;  // single thread; everything else default
  image_u8_t im{img.cols, img.rows, static_cast<int32_t>(img.step[0]),
                const_cast<uint8_t*>(img.ptr<uint8_t>(0))};
  for (auto _ : state) {
    zarray_t* dets = apriltag_detector_detect(td, &im);
    benchmark::DoNotOptimize(dets);
    apriltag_detections_destroy(dets);
  }
  apriltag_detector_destroy(td);
  tag36h11_destroy(tf);
}
BENCHMARK(BM_AprilTag36h11)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_ArucoDict4x4_50(benchmark::State& state) {
  const cv::Mat& img = frame(static_cast<int>(state.range(0)));
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  const cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  for (auto _ : state) {
    cv::aruco::detectMarkers(img, dict, corners, ids, params);
    benchmark::DoNotOptimize(ids);
  }
}
BENCHMARK(BM_ArucoDict4x4_50)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_PlainThreshold(benchmark::State& state) {
  const cv::Mat& img = frame(static_cast<int>(state.range(0)));
  cv::Mat out;
  for (auto _ : state) {
    cv::threshold(img, out, 128, 255, cv::THRESH_BINARY);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_PlainThreshold)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // single thread for every detector
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
