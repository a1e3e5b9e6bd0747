// The target spec: the default target's constraints, the files, errors, and the albedo functions.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "config/params.h"
#include "vision/target_spec.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

const std::string kTargets = std::string(VISGRASP_RESOURCE_DIR) + "/targets/";

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(TargetSpec, DefaultIsASodaCanWithinTheIssueLimits) {
  const TargetSpec s = defaultTargetSpec();
  EXPECT_DOUBLE_EQ(s.diameter, 0.070);
  EXPECT_LE(s.patternHeight(), 0.100 + 1e-12);
  for (double b : s.bands) EXPECT_GE(b, 0.012 - 1e-12);
  EXPECT_DOUBLE_EQ(s.bands[0], s.bands[4]);
  EXPECT_NEAR(s.circumference(), std::numbers::pi * 0.070, 1e-12);
  EXPECT_NO_THROW(validateTargetSpec(s, "default"));
}

TEST(TargetSpec, FilesMatchTheBuiltInFamily) {
  const TargetSpec file = loadTargetSpec(kTargets + "default.yaml");
  const TargetSpec def = defaultTargetSpec();
  EXPECT_EQ(file.id, def.id);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(file.bands[i], def.bands[i], 1e-12);
  EXPECT_NEAR(file.quiet, def.quiet, 1e-12);
  EXPECT_EQ(file.stripe_count, def.stripe_count);
  const TargetFamily fam = loadTargetFamily(kTargets + "family.yaml");
  const TargetFamily built = defaultTargetFamily();
  ASSERT_EQ(fam.targets.size(), built.targets.size());
  for (size_t i = 0; i < fam.targets.size(); ++i) {
    EXPECT_EQ(fam.targets[i].id, built.targets[i].id);
    EXPECT_EQ(fam.targets[i].stripe_count, built.targets[i].stripe_count);
    for (int b = 0; b < 5; ++b)
      EXPECT_NEAR(fam.targets[i].bands[b], built.targets[i].bands[b], 1e-12);
    for (double b : fam.targets[i].bands) EXPECT_GE(b, 0.012 - 1e-12);
    EXPECT_LE(fam.targets[i].patternHeight(), 0.100 + 1e-12);
  }
}

TEST(TargetSpec, SaveThenLoadRoundTrips) {
  TargetSpec s = defaultTargetFamily().targets[2];
  const std::string path = testing::TempDir() + "roundtrip.yaml";
  saveTargetSpec(s, path);
  const TargetSpec r = loadTargetSpec(path);
  EXPECT_EQ(r.id, s.id);
  EXPECT_EQ(r.name, s.name);
  for (int b = 0; b < 5; ++b) EXPECT_NEAR(r.bands[b], s.bands[b], 1e-9);
  EXPECT_NEAR(r.stripe_margin, s.stripe_margin, 1e-9);
  EXPECT_NEAR(r.diameter, s.diameter, 1e-9);
}

// Error messages name the file, the key and the reason.
void expectError(const std::string& text, const std::string& key, const std::string& reason) {
  const std::string path = writeTemp("bad_target.yaml", text);
  try {
    loadTargetFamily(path);
    FAIL() << "no error for " << key;
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(key), std::string::npos) << m;
    EXPECT_NE(m.find(reason), std::string::npos) << m;
  }
}

TEST(TargetSpec, BadFilesGiveClearErrors) {
  const std::string head = "%YAML:1.0\n---\ntarget:\n  id: 0\n  diameter_mm: 70\n";
  const std::string tail =
      "  stripe_count: 12\n  stripe_white_fraction: 0.35\n  stripe_margin_mm: 6\n";
  expectError(head + "  bands_mm: [14, 14, 44, 14, 12]\n" + tail, "bands_mm", "V1 == V5");
  expectError(head + "  bands_mm: [14, 14, 44]\n" + tail, "bands_mm", "list of 5");
  expectError(head + tail, "bands_mm", "missing");
  expectError(head + "  bands_mm: [14, 14, 44, 14, 14]\n  colour: red\n" + tail, "colour",
              "unknown key");
  expectError(head +
                  "  bands_mm: [14, 14, 44, 14, 14]\n  stripe_count: 2\n"
                  "  stripe_white_fraction: 0.35\n  stripe_margin_mm: 6\n",
              "stripe_count", "3 to 64");
  expectError("%YAML:1.0\n---\nsomething: 1\n", "target", "missing");
  try {
    loadTargetSpec("/nonexistent/target.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/target.yaml"), std::string::npos);
  }
}

TEST(TargetSpec, FamilyRejectsLookAlikes) {
  const std::string t =
      "  - {id: %d, diameter_mm: 70, bands_mm: [14, 14, 44, 14, 14], stripe_count: %d, "
      "stripe_white_fraction: 0.35, stripe_margin_mm: 6}\n";
  char a[300], b[300];
  std::snprintf(a, sizeof a, t.c_str(), 0, 12);
  std::snprintf(b, sizeof b, t.c_str(), 1, 8);
  expectError(std::string("%YAML:1.0\n---\ntargets:\n") + a + b, "bands_mm", "too alike");
}

TEST(TargetSpec, AlbedoFollowsTheBandsStripesAndQuietZone) {
  const TargetSpec s = defaultTargetSpec();
  const double mid_stripe = 0.5 * 2 * std::numbers::pi / s.stripe_count;  // stripe 0 centre
  const double gap = 0.0;                                                 // seam: black gap
  auto mid = [&](int b) { return s.bandTop(b) + 0.5 * s.bands[b]; };
  EXPECT_EQ(targetAlbedo(s, mid(0), gap), 0.0);
  EXPECT_EQ(targetAlbedo(s, mid(1), gap), 1.0);
  EXPECT_EQ(targetAlbedo(s, mid(2), gap), 0.0);
  EXPECT_EQ(targetAlbedo(s, mid(2), mid_stripe), 1.0);
  EXPECT_EQ(targetAlbedo(s, s.bandTop(2) + 0.5 * s.stripe_margin, mid_stripe), 0.0);  // margin
  EXPECT_EQ(targetAlbedo(s, mid(3), gap), 1.0);
  EXPECT_EQ(targetAlbedo(s, mid(4), gap), 0.0);
  EXPECT_EQ(targetAlbedo(s, -0.5 * s.quiet, gap), 1.0);
  EXPECT_EQ(targetAlbedo(s, s.patternHeight() + 0.5 * s.quiet, gap), 1.0);
  EXPECT_EQ(targetAlbedo(s, -s.quiet - 0.001, gap), s.can_albedo);
  // Periodic around the can, whatever the angle's sign or turn.
  EXPECT_EQ(targetAlbedo(s, mid(2), mid_stripe + 2 * std::numbers::pi),
            targetAlbedo(s, mid(2), mid_stripe));
  EXPECT_EQ(targetAlbedo(s, mid(2), -mid_stripe), 1.0);
  EXPECT_EQ(bandAt(s, -0.001), -1);
  EXPECT_EQ(bandAt(s, s.patternHeight() + 0.001), 5);
}

TEST(TargetSpec, BoxAverageMatchesMonteCarlo) {
  const TargetSpec s = defaultTargetSpec();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const double h0 = -0.02 + 0.13 * U(rng), dh = 0.02 * U(rng);
    const double p0 = -4 + 8 * U(rng), dp = 0.5 * U(rng);
    double sum = 0;
    const int n = 40000;
    for (int i = 0; i < n; ++i) sum += targetAlbedo(s, h0 + dh * U(rng), p0 + dp * U(rng));
    EXPECT_NEAR(targetAlbedoBox(s, h0, h0 + dh, p0, p0 + dp), sum / n, 0.015);
  }
}

}  // namespace
}  // namespace visgrasp
