// visgrasp-cli calibrate --board charuco:...: the ChArUco calibration on views rendered
// independently of the project's code (board_views.h: OpenCV's drawing of the board through a
// camera with known intrinsics and distortion), partial views among them; the refusals; and
// --print-board, whose image the project's own board finder reads whole.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "board_views.h"
#include "board_views_cli.h"
#include "cli_fixture.h"
#include "config/params.h"
#include "vision/board_calibration.h"

namespace visgrasp {
namespace {

using namespace test;

// A PNG file's resolution, dots per metre (x, y) from its pHYs chunk; 0 without one.
std::pair<double, double> pngDotsPerMetre(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {0, 0};
  const QByteArray d = f.readAll();
  const qsizetype i = d.indexOf("pHYs");
  if (i < 0 || i + 13 > d.size() || d[i + 12] != 1) return {0, 0};  // unit 1: the metre
  auto be32 = [&](qsizetype at) {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | uint8_t(d[at + k]);
    return double(v);
  };
  return {be32(i + 4), be32(i + 8)};
}  // kFx ..., Pose, BoardRenderer

class CalibrateCharucoCli : public BoardViewsCli {
 protected:
  static void SetUpTestSuite() {
    makeFolder();
    top_ = std::make_unique<QStringList>();
    const BoardRenderer r;
    const std::vector<Pose> good = charucoPoses();
    for (size_t i = 0; i < good.size(); ++i)
      *good_ << save(r.renderCharuco(good[i]), "view", int(i));
    // 9 views all in the image's top band (part of the board above the image).
    for (int i = 0; i < 9; ++i) {
      const Pose p{140.0 + 45 * i, 60.0, 0.6, 15.0 * ((i % 3) - 1), 20.0 * ((i % 3) - 1), 4.0 * i};
      *top_ << save(r.renderCharuco(p), "top", i);
    }
  }

  static inline std::unique_ptr<QStringList> top_;
};

// Recovers the intrinsics and distortion from views of which four show part of the board only;
// each view's corner count is reported; the written file loads through the camera-file loader.
TEST_F(CalibrateCharucoCli, RecoversIntrinsicsAndDistortionFromPartialViews) {
  const QString out = *dir_ + "/camera.yaml";
  const auto r = test::runCli(
      QStringList{"calibrate", "--board", kCharucoSpec, "--json", "--out", out} + *good_);
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString() << r.out.toStdString();
  const QJsonObject o = r.json();
  std::printf(
      "[ charuco calibration ] %d views: lx %.2f ly %.2f cx %.2f cy %.2f k1 %.4f k2 %.4f "
      "p1 %.5f p2 %.5f k3 %.4f, RMS %.3f px\n",
      int(o["views"].toArray().size()), o["lx"].toDouble(), o["ly"].toDouble(), o["cx"].toDouble(),
      o["cy"].toDouble(), o["k1"].toDouble(), o["k2"].toDouble(), o["p1"].toDouble(),
      o["p2"].toDouble(), o["k3"].toDouble(), o["rms_px"].toDouble());
  EXPECT_EQ(o["board"].toString(), QString(kCharucoSpec) + ":DICT_5X5_100");
  const QJsonArray views = o["views"].toArray();
  ASSERT_EQ(views.size(), good_->size()) << r.err.toStdString();
  for (int i = 0; i < views.size(); ++i) {
    const QJsonObject v = views[i].toObject();
    std::printf("[ charuco calibration ] view %2d: %2d corners, %.3f px\n", i, v["corners"].toInt(),
                v["rms_px"].toDouble());
    EXPECT_EQ(v["image"].toString(), (*good_)[i]);
    EXPECT_LT(v["rms_px"].toDouble(), 0.5) << i;
    if (i < 4) {  // part of the board outside the image
      EXPECT_GE(v["corners"].toInt(), vision::kMinViewCorners) << i;
      EXPECT_LT(v["corners"].toInt(), kCharucoCorners) << i;
    } else {
      EXPECT_EQ(v["corners"].toInt(), kCharucoCorners) << i;
    }
  }
  EXPECT_LT(o["rms_px"].toDouble(), 0.5);

  ParamSet p;
  ASSERT_NO_FATAL_FAILURE(expectTheRenderedCamera(out, &p));

  // The text report names the corner count of each view.
  const auto t =
      test::runCli(QStringList{"calibrate", "--board", kCharucoSpec, "--out", out} + *good_);
  ASSERT_EQ(t.exit_code, 0) << t.err.toStdString();
  EXPECT_TRUE(t.out.contains("per view: corners of 48")) << t.out.toStdString();
  EXPECT_TRUE(t.out.contains("RMS reprojection error")) << t.out.toStdString();
}

TEST_F(CalibrateCharucoCli, TooFewViewsAreRefused) {
  const QString out = *dir_ + "/few.yaml";
  const auto r = test::runCli(QStringList{"calibrate", "--board", kCharucoSpec, "--out", out} +
                              good_->mid(0, 5));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.err.contains("5 usable view(s)")) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains("at least 8")) << r.err.toStdString();
  EXPECT_FALSE(std::filesystem::exists(out.toStdString()));
}

TEST_F(CalibrateCharucoCli, ViewsInTheTopBandAreRefusedForCoverage) {
  const QString out = *dir_ + "/top.yaml";
  const auto r =
      test::runCli(QStringList{"calibrate", "--board", kCharucoSpec, "--out", out} + *top_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(r.err.contains("no board found")) << r.err.toStdString();  // all 9 are used
  EXPECT_TRUE(r.err.contains("do not cover the image")) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains("bottom-left, bottom, bottom-right")) << r.err.toStdString();
  EXPECT_FALSE(r.err.contains("top-left")) << r.err.toStdString();
  EXPECT_FALSE(std::filesystem::exists(out.toStdString()));
}

// Another dictionary than the board's: no marker is read, every image is named.
TEST_F(CalibrateCharucoCli, AnotherDictionaryFindsNoBoard) {
  const QString out = *dir_ + "/dict.yaml";
  const auto r = test::runCli(
      QStringList{"calibrate", "--board", QString(kCharucoSpec) + ":DICT_4X4_50", "--out", out} +
      good_->mid(4, 2));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.err.contains("0 usable view(s)")) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains((*good_)[4].toUtf8() + ": no board found")) << r.err.toStdString();
}

TEST_F(CalibrateCharucoCli, BadSpecsAreUsageErrors) {
  for (const char* spec :
       {"charuco:9x7:30mm", "charuco:9x7:30mm:32mm", "charuco:9x7:30mm:22mm:DICT_9X9_1",
        "charuco:15x15:30mm:22mm:DICT_4X4_50", "charuco:2x7:30mm:22mm"}) {
    const auto r = test::runCli({"calibrate", "--board", spec, "--out", "/tmp/x.yaml", "a.png"});
    EXPECT_EQ(r.exit_code, 2) << spec;
    EXPECT_TRUE(r.err.contains(spec)) << r.err.toStdString();
  }
}

// --print-board: a PNG at the asked resolution (in the file), whose board the project's finder
// reads whole, a chessboard's and a ChArUco board's.
TEST_F(CalibrateCharucoCli, PrintBoardWritesAFindableBoardAtItsSize) {
  struct Case {
    QString spec;
    int dpi, square_px, squares_x, squares_y;
  };
  for (const Case& c : {Case{kCharucoSpec, 150, 177, 9, 7},  // 30 mm at 150 dpi: 177.2 px
                        Case{"chessboard:9x6:25mm", 100, 98, 10, 7}}) {
    const QString png = *dir_ + "/board.png";
    const auto r = test::runCli(
        {"calibrate", "--print-board", c.spec, "--dpi", QString::number(c.dpi), "--out", png});
    ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("print at 100 %")) << r.out.toStdString();
    const auto [dpm_x, dpm_y] = pngDotsPerMetre(png);
    EXPECT_NEAR(dpm_x * 0.0254, c.dpi, 0.5);
    EXPECT_NEAR(dpm_y * 0.0254, c.dpi, 0.5);
    const cv::Mat img = cv::imread(png.toStdString(), cv::IMREAD_GRAYSCALE);
    // The squares and a white margin of half a square.
    EXPECT_EQ(img.cols, (c.squares_x + 1) * c.square_px - (c.square_px % 2));
    EXPECT_EQ(img.rows, (c.squares_y + 1) * c.square_px - (c.square_px % 2));
    std::string why;
    const auto board = vision::parseBoard(c.spec.toStdString(), &why);
    ASSERT_TRUE(board) << why;
    const vision::BoardView v = vision::findBoardCorners(img, *board);
    EXPECT_EQ(int(v.corners.size()), board->cornerCount()) << c.spec.toStdString();
  }
  const auto bad = test::runCli(
      {"calibrate", "--print-board", kCharucoSpec, "--dpi", "10", "--out", *dir_ + "/x.png"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(bad.err.contains("--dpi")) << bad.err.toStdString();
}

}  // namespace
}  // namespace visgrasp
