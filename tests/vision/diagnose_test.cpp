// Diagnostics (disabled by default; run with --gtest_also_run_disabled_tests): per-frame signed
// corner errors and rejecting stage of the rendered sweeps (the same views as detector_test), the
// failing frames and enlarged grey/binary crops written as PNG to $VISDIAG_DIR; Files runs the
// detector on the images listed in $VISDIAG_FILES.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

#include "vision/detector.h"
#include "vision_fixture.h"

namespace visgrasp {
namespace {

void diagnose(bool near, const std::vector<double>& dists, int frames, unsigned seed,
              const ParamSet& p = ParamSet()) {
  std::mt19937 rng(seed);
  const char* dir = std::getenv("VISDIAG_DIR");
  const TargetSpec spec = defaultTargetSpec();
  vision::Detector det;
  for (double d : dists) {
    int seen = 0, found = 0;
    double sx = 0, sy = 0;
    int n = 0;
    for (int i = 0; i < frames; ++i) {
      const test::Shot s = test::randomShot(p, spec, d, near, rng);
      EXPECT_EQ(s.status, RenderStatus::Ok) << renderStatusText(s.status);
      const CornerSet& t = near ? s.truth.near : s.truth.far;
      if (!t.allVisible()) continue;
      ++seen;
      const vision::Detection out = det.detect(s.image);
      const vision::Features& f = near ? out.near : out.far;
      const bool ok = f.found && f.id == spec.id;
      std::printf("%s d=%.2f #%d %s", near ? "near" : "far", d, i, ok ? "ok  " : "MISS");
      std::printf(" truth tl(%.2f,%.2f) br(%.2f,%.2f)", t.tl.px.x(), t.tl.px.y(), t.br.px.x(),
                  t.br.px.y());
      if (f.found) {
        std::printf(" id %d dtl(%+.2f,%+.2f) dbr(%+.2f,%+.2f) dtr(%+.2f,%+.2f) dbl(%+.2f,%+.2f)",
                    f.id, f.tl.x - t.tl.px.x(), f.tl.y - t.tl.px.y(), f.br.x - t.br.px.x(),
                    f.br.y - t.br.px.y(), f.tr.x - t.tr.px.x(), f.tr.y - t.tr.px.y(),
                    f.bl.x - t.bl.px.x(), f.bl.y - t.bl.px.y());
        sx += f.tl.x - t.tl.px.x() - (f.br.x - t.br.px.x());
        sy += f.tl.y - t.tl.px.y() - (f.br.y - t.br.px.y());
        ++n;
      }
      std::printf(" cand %zu stage %d/%d\n", out.candidates.size(), int(out.far_stage),
                  int(out.near_stage));
      found += ok;
      if (dir && (!ok || std::getenv("VISDIAG_ALL"))) {
        char name[256];
        std::snprintf(name, sizeof name, "%s/%s_%03d_%02d_%s.png", dir, near ? "near" : "far",
                      static_cast<int>(d * 100), i, ok ? "ok" : "miss");
        cv::imwrite(name, s.image);
        // Crop around the truth box, grey | binary, enlarged, truth corners marked.
        const double m = 0.25 * (t.br.px.y() - t.tl.px.y()) + 6;
        cv::Rect r(cv::Point(int(t.tl.px.x() - m), int(t.tl.px.y() - m)),
                   cv::Point(int(t.br.px.x() + m), int(t.br.px.y() + m)));
        r &= cv::Rect(0, 0, s.image.cols, s.image.rows);
        const int k = std::max(1, 400 / std::max(r.width, r.height));
        cv::Mat g, b, both;
        cv::resize(s.image(r), g, {}, k, k, cv::INTER_NEAREST);
        cv::resize(det.binary()(r) * 255, b, {}, k, k, cv::INTER_NEAREST);
        cv::hconcat(g, b, both);
        cv::cvtColor(both, both, cv::COLOR_GRAY2BGR);
        for (int half = 0; half < 2; ++half)
          for (const TruthPoint* q : {&t.tl, &t.tr, &t.bl, &t.br})
            cv::circle(both,
                       {int((q->px.x() + 0.5 - r.x) * k) + half * g.cols,
                        int((q->px.y() + 0.5 - r.y) * k)},
                       3, {0, 0, 255}, -1);
        if (f.found)
          for (const cv::Point2d* q : {&f.tl, &f.tr, &f.bl, &f.br})
            cv::circle(both, {int((q->x + 0.5 - r.x) * k), int((q->y + 0.5 - r.y) * k)}, 3,
                       {0, 255, 0}, -1);
        std::string crop = name;
        crop.replace(crop.size() - 4, 4, "_crop.png");
        cv::imwrite(crop, both);
      }
    }
    std::printf("== %s d=%.2f found %d/%d  mean (tl-br) dx %.2f dy %.2f\n", near ? "near" : "far",
                d, found, seen, n ? sx / n : 0, n ? sy / n : 0);
  }
}

TEST(DISABLED_Diagnose, Far) {
  diagnose(false, {0.25, 0.35, 0.5, 0.8, 1.2, 1.6, 2.0}, 40, 11);
}
TEST(DISABLED_Diagnose, UnevenLight) {
  ParamSet p;  // as DetectorRendered.SurvivesUnevenLight
  p.set("render.light_ambient", 0.3);
  p.set("render.light_diffuse", 0.9);
  p.set("render.light_azimuth", 1.0);
  p.set("render.noise_sigma", 4.0);
  diagnose(false, {0.4, 0.8, 1.2}, 10, 15, p);
}
TEST(DISABLED_Diagnose, Near) {
  diagnose(true, {0.10, 0.15, 0.2, 0.3, 0.45}, 40, 12);
}

}  // namespace
}  // namespace visgrasp

namespace visgrasp {
namespace {
// Runs the detector on the images listed in $VISDIAG_FILES (space separated) and prints it.
TEST(DISABLED_Diagnose, Files) {
  const char* files = std::getenv("VISDIAG_FILES");
  if (!files) GTEST_SKIP();
  std::string all = files, f;
  std::istringstream in(all);
  vision::Detector det;
  while (in >> f) {
    cv::Mat g = cv::imread(f, cv::IMREAD_GRAYSCALE);
    if (g.cols > 640) cv::resize(g, g, cv::Size(640, 640 * g.rows / g.cols), 0, 0, cv::INTER_AREA);
    const vision::Detection d = det.detect(g);
    std::printf(
        "%s: far %d (%.1f,%.1f)-(%.1f,%.1f) stage %d near %d (%.1f,%.1f)-(%.1f,%.1f) stage %d "
        "id %d\n",
        f.c_str(), d.far.found, d.far.tl.x, d.far.tl.y, d.far.br.x, d.far.br.y,
        static_cast<int>(d.far_stage), d.near.found, d.near.tl.x, d.near.tl.y, d.near.br.x,
        d.near.br.y, static_cast<int>(d.near_stage), d.id);
    for (const vision::Candidate& c : d.candidates)
      std::printf("  candidate kind %d (%.0f,%.0f) id %d\n", static_cast<int>(c.kind), c.p.x, c.p.y,
                  c.id);
    if (const char* dir = std::getenv("VISDIAG_DIR")) {
      cv::Mat c, b;
      cv::cvtColor(g, c, cv::COLOR_GRAY2BGR);
      cv::cvtColor(det.binary() * 255, b, cv::COLOR_GRAY2BGR);
      for (cv::Mat* m : {&c, &b}) {
        if (d.far.found) cv::rectangle(*m, d.far.tl, d.far.br, {0, 0, 255});
        if (d.near.found) cv::rectangle(*m, d.near.tl, d.near.br, {0, 255, 0});
      }
      cv::hconcat(c, b, c);
      const std::string name = f.substr(f.find_last_of('/') + 1);
      cv::imwrite(std::string(dir) + "/file_" + name + ".png", c);
    }
  }
}
}  // namespace
}  // namespace visgrasp
