// Run-length codes: the thesis's ratio test, its robustness to a threshold bias, ID
// discrimination, the near codes and the stripe count read from a projected bar.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vision/run_code.h"

namespace visgrasp::vision {
namespace {

std::array<double, 5> scaled(const TargetSpec& s, double px_per_m, double bias = 0) {
  std::array<double, 5> r;
  for (int i = 0; i < 5; ++i) r[i] = s.bands[i] * px_per_m + (i % 2 == 0 ? 2 * bias : -2 * bias);
  return r;
}

TEST(RunCode, EveryFamilyMemberReadsAsItself) {
  const TargetFamily fam = defaultTargetFamily();
  for (size_t i = 0; i < fam.targets.size(); ++i)
    for (double scale : {300.0, 1000.0, 4000.0}) {
      const auto runs = scaled(fam.targets[i], scale);
      int found = -1;
      for (size_t f = 0; f < fam.targets.size(); ++f)
        if (matchFarCode(runs, true, fam, {}, nullptr, int(f)) >= 0 &&
            matchFarCode(runs, false, fam, {}, nullptr, int(f)) >= 0) {
          EXPECT_EQ(found, -1) << "two IDs fit target " << i;
          found = int(f);
        }
      EXPECT_EQ(found, int(i)) << "scale " << scale;
    }
}

TEST(RunCode, ThresholdBiasThatWidensEveryBlackBandPasses) {
  // Thesis 3.3.1: a bad threshold widens all black runs alike ({6,4,6,4,6} for {5,5,5,5,5}).
  const TargetFamily fam = defaultTargetFamily();
  const auto runs = scaled(fam.targets[0], 400.0, 1.5);  // 1.5 px per edge at ~5.6 px bands
  double err = 0;
  EXPECT_EQ(matchFarCode(runs, true, fam, {}, &err, 0), 0);
  EXPECT_LT(err, 0.05);
}

TEST(RunCode, WrongCodesAreRejected) {
  const TargetFamily fam = defaultTargetFamily();
  // A plain grating {5,5,5,5,5} passes the thesis's ratio alone for ID 3 (V2 = V4 = V3 + V1 - 8
  // mm); the bottom ratio and the pair sums reject it for ID 0.
  EXPECT_EQ(matchFarCode({5, 5, 5, 5, 5}, true, fam, {}, nullptr, 0), -1);
  EXPECT_EQ(matchFarCode({10, 5, 30, 5, 3}, true, fam, {}), -1);  // V1 != V5
  EXPECT_EQ(matchFarCode({0, 5, 30, 5, 5}, true, fam, {}), -1);   // empty run
  EXPECT_EQ(matchFarCode({10, 10, 31, 10, 10}, true, fam, {}, nullptr, 0), 0);
}

TEST(RunCode, RunLengthsOfAColumn) {
  const unsigned char col[] = {1, 1, 0, 0, 0, 1, 0, 0};
  std::vector<vision::Run> runs;
  runLengths(col, 8, 1, 10, runs);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].start, 10);
  EXPECT_TRUE(runs[0].white);
  EXPECT_EQ(runs[1].length, 3);
  EXPECT_FALSE(runs[1].white);
  EXPECT_EQ(runs[3].end(), 18);
}

TEST(RunCode, NearCodesCompareStripeByStripe) {
  const std::vector<vision::Run> a = {{10, 4, true}, {30, 5, true}};
  const std::vector<vision::Run> b = {{11, 4, true}, {29, 6, true}};
  const std::vector<vision::Run> c = {{10, 4, true}};
  const std::vector<vision::Run> d = {{10, 4, true}, {36, 5, true}};
  EXPECT_TRUE(nearCodesEqual(a, b, 2));
  EXPECT_FALSE(nearCodesEqual(a, c, 2));
  EXPECT_FALSE(nearCodesEqual(a, d, 2));
  EXPECT_FALSE(nearCodesEqual({}, {}, 2));
}

// A dash of the glue-flap line (1-2 px) between stripes is dropped; a stripe is kept, also a
// narrow one among narrow ones (a short bar far off), and a code of one stripe is left alone.
TEST(RunCode, HairlinesAreDroppedStripesKept) {
  std::vector<vision::Run> row = {{10, 30, true}, {60, 1, true}, {90, 28, true}, {140, 2, true},
                                  {170, 9, true}};
  vision::dropHairlines(row);
  ASSERT_EQ(row.size(), 3u);
  EXPECT_EQ(row[0].start, 10);
  EXPECT_EQ(row[1].start, 90);
  EXPECT_EQ(row[2].start, 170);
  std::vector<vision::Run> narrow = {{10, 2, true}, {20, 2, true}, {30, 1, true}};
  vision::dropHairlines(narrow);
  EXPECT_EQ(narrow.size(), 3u);
  std::vector<vision::Run> one = {{10, 1, true}};
  vision::dropHairlines(one);
  EXPECT_EQ(one.size(), 1u);
}

// Stripe centres projected exactly (pinhole, level camera) for a cylinder off the optical axis.
TEST(RunCode, StripeCountFromAProjectedBar) {
  const double lx = 580, cx = 319.5, R = 0.035;
  for (int N : {8, 10, 12, 16})
    for (double d : {0.10, 0.2, 0.45})
      for (double az : {-0.3, 0.0, 0.25}) {
        const double ax = d * std::sin(az), az_ = d * std::cos(az);  // axis in the camera frame
        std::vector<double> centres, clear;
        const double facing = std::atan2(-ax, -az_);  // direction from the axis to the camera
        for (int k = 0; k < N; ++k) {
          const double phi = (k + 0.5) * 2 * std::numbers::pi / N + 0.1 * N;
          const double px = ax + R * std::sin(phi), pz = az_ + R * std::cos(phi);
          // visible when the surface normal faces the camera
          if (std::cos(phi - facing) <= 0.2) continue;
          centres.push_back(cx + lx * px / pz);
          // (clear of the limb, where the surface turns away from the camera, cos = R / d)
          if (std::cos(phi - facing) > R / d + 0.15) clear.push_back(centres.back());
        }
        std::sort(centres.begin(), centres.end());
        std::sort(clear.begin(), clear.end());
        const double half = std::asin(R / d), axis = std::atan2(ax, az_);
        const double uL = cx + lx * std::tan(axis - half), uR = cx + lx * std::tan(axis + half);
        const double n = estimateStripeCount(centres, uL, uR, lx, cx);
        EXPECT_NEAR(n / N, 1.0, 0.03) << "N " << N << " d " << d << " az " << az;
        // Equally spaced between the true silhouettes; a silhouette a tenth of the width inside
        // the limb (the outermost column that read the bar, up close) bends the spacings, by
        // 5 % or more with four stripes (three can stay nearly even: the count moves instead).
        if (clear.size() < 3) continue;
        double spread = 0, bent = 0;
        estimateStripeCount(clear, uL, uR, lx, cx, &spread);
        estimateStripeCount(clear, uL + 0.1 * (uR - uL), uR, lx, cx, &bent);
        EXPECT_LT(spread, 1e-6) << "N " << N << " d " << d << " az " << az;
        EXPECT_GT(bent, clear.size() >= 4 ? 0.05 : 1e-4)
            << "N " << N << " d " << d << " az " << az;
      }
}

}  // namespace
}  // namespace visgrasp::vision
