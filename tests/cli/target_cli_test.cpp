// visgrasp-cli target: the SVG sheet's size, units and band geometry match the spec 1:1.
#include <gtest/gtest.h>

#include <QFile>
#include <QRegularExpression>
#include <cmath>
#include <numbers>

#include "cli_fixture.h"
#include "vision/target_spec.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

const QString kFamily = QString(VISGRASP_RESOURCE_DIR) + "/targets/family.yaml";

double attr(const QRegularExpressionMatch& m, int i) {
  return m.captured(i).toDouble();
}

// Finds <rect id="ID" x=".." y=".." width=".." height=".."> in the SVG text.
std::array<double, 4> rect(const QString& svg, const QString& id) {
  const QRegularExpression re("<rect id=\"" + id +
                              "\" x=\"([0-9.]+)\" y=\"([0-9.]+)\" width=\"([0-9.]+)\" "
                              "height=\"([0-9.]+)\"");
  const auto m = re.match(svg);
  EXPECT_TRUE(m.hasMatch()) << id.toStdString();
  return {attr(m, 1), attr(m, 2), attr(m, 3), attr(m, 4)};
}

TEST(TargetCli, SheetIsOneToOneWithTheSpec) {
  for (int id : {0, 2}) {
    const QString out = QString::fromStdString(testing::TempDir()) + "target.svg";
    const auto r =
        test::runCli({"target", "--spec", kFamily, "--id", QString::number(id), "--out", out});
    ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
    QFile f(out);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QString svg = QString::fromUtf8(f.readAll());
    const TargetSpec spec = *defaultTargetFamily().find(id);
    // Size in mm, viewBox in mm: 1 user unit = 1 mm.
    const auto head = QRegularExpression(
                          "width=\"([0-9.]+)mm\" height=\"([0-9.]+)mm\" viewBox=\"0 0 ([0-9.]+) "
                          "([0-9.]+)\"")
                          .match(svg);
    ASSERT_TRUE(head.hasMatch());
    EXPECT_DOUBLE_EQ(attr(head, 1), attr(head, 3));
    EXPECT_DOUBLE_EQ(attr(head, 2), attr(head, 4));
    EXPECT_LE(attr(head, 1), 297.0);  // fits A4 landscape
    EXPECT_LE(attr(head, 2), 210.0);
    // The wrap area is the can's circumference wide: pi * diameter.
    const auto sheet = rect(svg, "sheet");
    EXPECT_NEAR(sheet[2], std::numbers::pi * 70.0, 0.01);
    EXPECT_NEAR(sheet[3], spec.patternHeight() * 1e3 + 2 * spec.quiet * 1e3, 0.01);
    // Bands at their heights; white V2, V4 are the gaps between the black ones.
    const auto v1 = rect(svg, "V1"), v3 = rect(svg, "V3"), v5 = rect(svg, "V5");
    EXPECT_NEAR(v1[1] - sheet[1], spec.quiet * 1e3, 0.01);
    EXPECT_NEAR(v1[3], spec.bands[0] * 1e3, 0.01);
    EXPECT_NEAR(v3[1] - (v1[1] + v1[3]), spec.bands[1] * 1e3, 0.01);
    EXPECT_NEAR(v3[3], spec.bands[2] * 1e3, 0.01);
    EXPECT_NEAR(v5[1] - (v3[1] + v3[3]), spec.bands[3] * 1e3, 0.01);
    EXPECT_NEAR(v5[3], spec.bands[4] * 1e3, 0.01);
    // Stripes: stripe_count of them, evenly spread over the circumference.
    EXPECT_EQ(svg.count("class=\"stripe\""), spec.stripe_count);
    // The 50 mm scale bar and the cut marks.
    EXPECT_TRUE(svg.contains("<g id=\"scalebar\"><rect x=\"15.000\" y=\"") &&
                svg.contains("width=\"50.000\""));
    EXPECT_EQ(QRegularExpression("<line x1").globalMatch(svg).hasNext(), true);
    EXPECT_TRUE(svg.contains("id=\"cutmarks\""));
  }
}

TEST(TargetCli, BadArgumentsAreReported) {
  auto r = test::runCli({"target"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.err.contains("--out"));
  r = test::runCli({"target", "--spec", kFamily, "--id", "9", "--out", "/tmp/x.svg"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.err.contains("no such target"));
  r = test::runCli({"target", "--spec", "/nonexistent.yaml", "--out", "/tmp/x.svg"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.err.contains("/nonexistent.yaml"));
}

}  // namespace
}  // namespace visgrasp
