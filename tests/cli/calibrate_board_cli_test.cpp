// visgrasp-cli calibrate --board: the standard chessboard calibration on views rendered
// independently of the project's code (board_views.h) with known intrinsics and distortion; the
// written file loads as a camera file.
#include <gtest/gtest.h>

#include <QDir>
#include <QJsonArray>
#include <QTemporaryDir>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "board_views.h"
#include "board_views_cli.h"
#include "cli_fixture.h"
#include "config/params.h"

namespace visgrasp {
namespace {

using namespace test;  // kFx ..., Pose, BoardRenderer

class CalibrateBoardCli : public BoardViewsCli {
 protected:
  static void SetUpTestSuite() {
    makeFolder();
    corner_ = std::make_unique<QStringList>();
    const BoardRenderer r;
    const std::vector<test::Pose> good = coveringPoses();
    for (size_t i = 0; i < good.size(); ++i) *good_ << save(r.render(good[i]), "view", int(i));
    // 9 views all in the image's top-left cell (small, far).
    for (int i = 0; i < 9; ++i) {
      const test::Pose p{100.0 + 8 * (i % 3),  80.0 + 6 * (i / 3),   1.1,
                         20.0 * ((i % 3) - 1), 20.0 * ((i / 3) - 1), 3.0 * i};
      *corner_ << save(r.render(p), "corner", i);
    }
    blank_ = std::make_unique<QString>(save(cv::Mat(kH, kW, CV_8U, cv::Scalar(120)), "blank", 0));
  }

  static inline std::unique_ptr<QStringList> corner_;
  static inline std::unique_ptr<QString> blank_;
};

const QString kBoard = "chessboard:9x6:25mm";

// Recovers the intrinsics and distortion; the written file loads through the camera-file
// loader; the image without a board is named.
TEST_F(CalibrateBoardCli, RecoversIntrinsicsAndDistortionAndWritesALoadableFile) {
  const QString out = *dir_ + "/camera.yaml";
  const auto r = test::runCli(QStringList{"calibrate", "--board", kBoard, "--json", "--out", out} +
                              *good_ + QStringList{*blank_});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString() << r.out.toStdString();
  const QJsonObject o = r.json();
  std::printf(
      "[ board calibration ] %d views: lx %.2f ly %.2f cx %.2f cy %.2f k1 %.4f k2 %.4f "
      "p1 %.5f p2 %.5f k3 %.4f, RMS %.3f px\n",
      int(o["views"].toArray().size()), o["lx"].toDouble(), o["ly"].toDouble(), o["cx"].toDouble(),
      o["cy"].toDouble(), o["k1"].toDouble(), o["k2"].toDouble(), o["p1"].toDouble(),
      o["p2"].toDouble(), o["k3"].toDouble(), o["rms_px"].toDouble());
  EXPECT_EQ(o["views"].toArray().size(), good_->size());
  EXPECT_EQ(o["no_board"].toArray(), QJsonArray{*blank_});
  EXPECT_TRUE(r.err.contains(blank_->toUtf8())) << r.err.toStdString();
  EXPECT_EQ(o["image_width"].toInt(), kW);
  EXPECT_EQ(o["image_height"].toInt(), kH);
  EXPECT_LT(o["rms_px"].toDouble(), 0.5);
  for (const auto& v : o["views"].toArray()) EXPECT_LT(v.toObject()["rms_px"].toDouble(), 0.5);

  // The file, through the project's camera-file loader.
  ParamSet p;
  ASSERT_NO_FATAL_FAILURE(expectTheRenderedCamera(out, &p));
  EXPECT_DOUBLE_EQ(p.get("camera.lx"), o["lx"].toDouble());
  EXPECT_DOUBLE_EQ(p.get("camera.k1"), o["k1"].toDouble());

  // The text report: the RMS and each view's error, the image without a board.
  const auto t = test::runCli(QStringList{"calibrate", "--board", kBoard, "--out", out} + *good_ +
                              QStringList{*blank_});
  ASSERT_EQ(t.exit_code, 0) << t.err.toStdString();
  EXPECT_TRUE(t.out.contains("RMS reprojection error")) << t.out.toStdString();
  EXPECT_TRUE(t.out.contains("no board found in: " + blank_->toUtf8())) << t.out.toStdString();
  for (const QString& g : *good_) EXPECT_TRUE(t.out.contains(g.toUtf8())) << g.toStdString();
}

TEST_F(CalibrateBoardCli, TooFewViewsAreRefused) {
  const QString out = *dir_ + "/few.yaml";
  const auto r = test::runCli(QStringList{"calibrate", "--board", kBoard, "--out", out} +
                              good_->mid(0, 5) + QStringList{*blank_});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.err.contains("5 usable view(s)")) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains("at least 8")) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains(blank_->toUtf8())) << r.err.toStdString();
  EXPECT_FALSE(std::filesystem::exists(out.toStdString()));
}

TEST_F(CalibrateBoardCli, ViewsInOneCornerAreRefusedForCoverage) {
  const QString out = *dir_ + "/corner.yaml";
  const auto r = test::runCli(QStringList{"calibrate", "--board", kBoard, "--out", out} + *corner_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(r.err.contains("no board found")) << r.err.toStdString();  // all 9 are used
  EXPECT_TRUE(r.err.contains("do not cover the image")) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains("bottom-right")) << r.err.toStdString();
  EXPECT_FALSE(r.err.contains("top-left")) << r.err.toStdString();
  EXPECT_FALSE(std::filesystem::exists(out.toStdString()));
}

TEST_F(CalibrateBoardCli, BadBoardSpecIsAUsageError) {
  const auto r = test::runCli(
      {"calibrate", "--board", "chessboard:9by6", "--out", "/tmp/x.yaml", good_->first()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.err.contains("chessboard:COLSxROWS:SIZEmm")) << r.err.toStdString();
}

}  // namespace
}  // namespace visgrasp
