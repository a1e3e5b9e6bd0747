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

#include "outside_set.h"
#include "visgrasp_test_paths.h"

namespace visgrasp {
namespace {

namespace fs = std::filesystem;
using outside::quantile;

// What the detector does on the subset at this branch's start (main at 6193f2b; docs/vision.md:
// far 15/18, near 8/12, corner error median 0.65 px, p90 3.23 px), pinned with a tolerance (one
// image fewer per kind, errors 25 % higher). Not a goal: the detector is being improved in
// parallel, and these pins are to be raised with it.
constexpr int kFarDetected = 14, kNearDetected = 7;
constexpr double kMedianError = 0.81, kP90Error = 4.04;

TEST(SecondSet, DetectsTheTargetAgainstGroundTruth) {
  outside::SetScore s;
  std::string error;
  ASSERT_TRUE(outside::scoreSet(fs::path(VISGRASP_TEST_DATA_DIR) / "second_set", &s, &error))
      << error;
  for (const std::string& f : s.missed) std::printf("  missed: %s\n", f.c_str());
  outside::printHeadline("second set subset", s);
  const std::vector<double> all = s.allErrors();
  ASSERT_GE(s.far.n, 15);
  ASSERT_GE(s.near.n, 10);
  ASSERT_GE(s.negatives, 4);
  EXPECT_GE(s.far.detected, kFarDetected);
  EXPECT_GE(s.near.detected, kNearDetected);
  EXPECT_LE(quantile(all, 0.5), kMedianError);
  EXPECT_LE(quantile(all, 0.9), kP90Error);
  EXPECT_EQ(s.wrong_id, 0);
  EXPECT_EQ(s.off_can, 0);
  EXPECT_EQ(s.false_pos, 0);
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
