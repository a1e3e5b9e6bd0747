// The whole target detector on one 640x480 frame rendered by the simulator, and on the same
// frames the detectors a user would otherwise pick (AprilTag 3 tag36h11, OpenCV ArUco
// DICT_4X4_50, default settings) and a plain threshold pass; then all three on the outside sets'
// images, frames no code of the project made. Single thread; report medians.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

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

void BM_VisgraspDetectorThesisMode(benchmark::State& state) {
  const cv::Mat& img = frame(static_cast<int>(state.range(0)));
  vision::DetectorConfig cfg;
  cfg.mode = vision::Mode::Thesis;
  vision::Detector det(cfg);
  for (auto _ : state) benchmark::DoNotOptimize(det.detect(img));
}
BENCHMARK(BM_VisgraspDetectorThesisMode)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

// AprilTag 3, tag36h11, one thread, everything else default.
struct AprilTag {
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  AprilTag() {
    apriltag_detector_add_family(detector, family);
    detector->nthreads = 1;
  }
  ~AprilTag() {
    apriltag_detector_destroy(detector);
    tag36h11_destroy(family);
  }
  AprilTag(const AprilTag&) = delete;
  AprilTag& operator=(const AprilTag&) = delete;
  int detect(const cv::Mat& img) {
    image_u8_t im{img.cols, img.rows, static_cast<int32_t>(img.step[0]),
                  const_cast<uint8_t*>(img.ptr<uint8_t>(0))};
    zarray_t* dets = apriltag_detector_detect(detector, &im);
    const int n = zarray_size(dets);
    apriltag_detections_destroy(dets);
    return n;
  }
};

// OpenCV ArUco, DICT_4X4_50, default parameters.
struct Aruco {
  cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  int detect(const cv::Mat& img) {
    cv::aruco::detectMarkers(img, dict, corners, ids, params);
    return static_cast<int>(ids.size());
  }
};

void BM_AprilTag36h11(benchmark::State& state) {
  const cv::Mat& img = frame(static_cast<int>(state.range(0)));
  AprilTag tag;
  for (auto _ : state) benchmark::DoNotOptimize(tag.detect(img));
}
BENCHMARK(BM_AprilTag36h11)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_ArucoDict4x4_50(benchmark::State& state) {
  const cv::Mat& img = frame(static_cast<int>(state.range(0)));
  Aruco aruco;
  for (auto _ : state) benchmark::DoNotOptimize(aruco.detect(img));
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

// The images of an outside set's img/ folder, grey, in name order (loaded once, when first run).
const std::vector<cv::Mat>& outsideFrames(const std::string& set) {
  static std::map<std::string, std::vector<cv::Mat>> cache;
  auto [it, added] = cache.try_emplace(set);
  if (added) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& e :
         std::filesystem::directory_iterator(std::filesystem::path(set) / "img", ec))
      files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      cv::Mat g = cv::imread(f.string(), cv::IMREAD_GRAYSCALE);
      if (!g.empty()) it->second.push_back(g);
    }
  }
  return it->second;
}

// The detector configured for the set's camera (its camera.yaml, when there is one).
vision::DetectorConfig outsideConfig(const std::string& set) {
  ParamSet p;
  const std::filesystem::path camera = std::filesystem::path(set) / "camera.yaml";
  if (std::filesystem::exists(camera)) p.loadFile(camera.string(), {"camera."});
  return vision::DetectorConfig::fromParams(p);
}

// This thread's CPU time, us (what one frame costs one core, whatever else the machine runs).
double threadCpuMicros() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e6 + double(t.tv_nsec) * 1e-3;
}

// One frame of the set per iteration, in turn. Counters: the median and 99th percentile of the
// per-frame wall times (median_us, p99_us) and thread CPU times (median_cpu_us, p99_cpu_us), and
// what the detector reported over one pass of the set (`detections`: the frames whose far pattern
// the detector found, or the tags and markers reported; the outside sets hold no AprilTag and no
// ArUco marker, so those two measure the cost of their search on such frames).
template <class Detect>
void runOutsideSet(benchmark::State& state, const std::string& set, Detect detect) {
  const std::vector<cv::Mat>& frames = outsideFrames(set);
  if (frames.empty()) return state.SkipWithError(("no images in " + set + "/img").c_str());
  int detections = 0;
  for (const cv::Mat& f : frames) detections += detect(f);
  std::vector<double> wall_us, cpu_us;
  size_t i = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = threadCpuMicros();
    benchmark::DoNotOptimize(detect(frames[i++ % frames.size()]));
    cpu_us.push_back(threadCpuMicros() - c0);
    wall_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["detections"] = detections;
  auto quantile = [](std::vector<double>& v, int percent) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, v.size() * size_t(percent) / 100)];
  };
  state.counters["median_us"] = quantile(wall_us, 50);
  state.counters["p99_us"] = quantile(wall_us, 99);
  state.counters["median_cpu_us"] = quantile(cpu_us, 50);
  state.counters["p99_cpu_us"] = quantile(cpu_us, 99);
}

// The outside sets: the folders in VISGRASP_OUTSIDE_SET (':'-separated; each with an img/), or
// the committed subsets of both (tests/data/vision_dev, tests/data/second_set; docs/vision.md).
// Each set's benchmarks are named by its folder (BM_VisgraspDetectorOutsideSet/second_set ...)
// and run five passes over its images, so that every frame counts alike.
void registerOutsideSets() {
  constexpr int kPasses = 5;
  const char* env = std::getenv("VISGRASP_OUTSIDE_SET");
  std::stringstream list(env ? env : VISGRASP_OUTSIDE_SUBSETS);
  for (std::string set; std::getline(list, set, ':');) {
    if (set.empty()) continue;
    std::filesystem::path folder = std::filesystem::path(set).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();  // a trailing '/'
    std::error_code ec;
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(folder / "img", ec))
      files += e.is_regular_file();
    using Run = std::function<void(benchmark::State&, const std::string&)>;
    const std::pair<const char*, Run> detectors[] = {
        {"BM_VisgraspDetectorOutsideSet",
         [](benchmark::State& state, const std::string& s) {
           vision::Detector det(outsideConfig(s));
           runOutsideSet(state, s, [&](const cv::Mat& f) { return int(det.detect(f).far.found); });
         }},
        {"BM_AprilTag36h11OutsideSet",
         [](benchmark::State& state, const std::string& s) {
           AprilTag tag;
           runOutsideSet(state, s, [&](const cv::Mat& f) { return tag.detect(f); });
         }},
        {"BM_ArucoDict4x4_50OutsideSet", [](benchmark::State& state, const std::string& s) {
           Aruco aruco;
           runOutsideSet(state, s, [&](const cv::Mat& f) { return aruco.detect(f); });
         }}};
    for (const auto& [bench, run] : detectors)
      benchmark::RegisterBenchmark((std::string(bench) + "/" + folder.filename().string()).c_str(),
                                   [set, run](benchmark::State& state) { run(state, set); })
          ->Iterations(std::max(1, kPasses * files))
          ->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // single thread for every detector
  registerOutsideSets();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
