#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <cstdio>
#include "vision/detector.h"
#include "vision_fixture.h"
using namespace visgrasp;
TEST(Explore, Sweep) {
  ParamSet p;
  std::mt19937 rng(1);
  vision::Detector det;
  for (double d : {0.10, 0.15, 0.25, 0.35, 0.45, 0.8, 1.2, 1.6, 2.0, 2.4}) {
    for (bool near : {false, true}) {
      int n = 0, ok = 0; double err = 0;
      for (int i = 0; i < 20; ++i) {
        auto s = test::randomShot(p, defaultTargetSpec(), d, near, rng);
        const auto& cs = near ? s.truth.near : s.truth.far;
        if (!cs.allVisible()) continue;
        ++n;
        auto r = det.detect(s.image);
        const auto& f = near ? r.near : r.far;
        double e1 = f.found ? std::hypot(f.tl.x - cs.tl.px.x(), f.tl.y - cs.tl.px.y()) : -1;
        if (f.found) { ++ok; err += e1; }
        static int dumped = 0;
        if ((e1 < 0 || e1 > 3) && dumped < 40 && !near && d > 0.7) { ++dumped; char nm[100]; snprintf(nm, 100, "/tmp/fail_%03d_%s_%d.png", int(d*100), near?"n":"f", i); cv::imwrite(nm, s.image);
          printf("FAIL %s truth tl %.1f %.1f br %.1f %.1f got %d %.1f %.1f %.1f %.1f\n", nm, cs.tl.px.x(), cs.tl.px.y(), cs.br.px.x(), cs.br.px.y(), f.found, f.tl.x, f.tl.y, f.br.x, f.br.y); }
        if (false) { cv::imwrite("/tmp/vis_" + std::to_string(int(d*100)) + (near?"n":"f") + ".png", s.image);
          cv::imwrite("/tmp/visb_" + std::to_string(int(d*100)) + (near?"n":"f") + ".png", det.binary()*255);
          printf("  truth tl %.1f %.1f br %.1f %.1f; cands %zu found %d (%.1f %.1f)\n", cs.tl.px.x(), cs.tl.px.y(), cs.br.px.x(), cs.br.px.y(), r.candidates.size(), f.found, f.tl.x, f.tl.y);
          for (auto& c : r.candidates) printf("    cand %d %.0f %.0f\n", c.kind, c.p.x, c.p.y);
        }
      }
      printf("d=%.2f %s: %d/%d mean tl err %.2f\n", d, near?"near":"far", ok, n, ok?err/ok:0.0);
    }
  }
}
