// visgrasp-cli calibrate --board: the standard chessboard calibration on views rendered here,
// independently of the project's code (OpenCV's undistortPoints and a ray-plane intersection
// only), with known intrinsics and distortion; the written file loads as a camera file.
#include <gtest/gtest.h>

#include <QDir>
#include <QJsonArray>
#include <cmath>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "cli_fixture.h"
#include "config/params.h"

namespace visgrasp {
namespace {

constexpr double kFx = 600, kFy = 610, kCx = 320, kCy = 240, kK1 = -0.15, kK2 = 0.02;
constexpr int kW = 640, kH = 480;
constexpr int kCols = 9, kRows = 6;  // inner corners
constexpr double kSquare = 0.025;    // m
constexpr int kSub = 3;              // supersamples per pixel and axis

// A board pose: the centre of its inner-corner grid projects (pinhole) to (u, v) at depth z,
// the board tilted by (rx, ry, rz) degrees.
struct Pose {
  double u, v, z, rx, ry, rz;
};

// Renders views of the chessboard: for each output subsample, the ray it comes from (the pixel
// undistorted with cv::undistortPoints to convergence), intersected with the board's plane; the
// subsamples' grey levels averaged (anti-aliased, sharp corners).
class BoardRenderer {
 public:
  BoardRenderer() {
    std::vector<cv::Point2d> px;
    px.reserve(size_t(kW) * kH * kSub * kSub);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        for (int j = 0; j < kSub; ++j)
          for (int i = 0; i < kSub; ++i)
            px.emplace_back(x + (i + 0.5) / kSub - 0.5, y + (j + 0.5) / kSub - 0.5);
    const cv::Matx33d k(kFx, 0, kCx, 0, kFy, kCy, 0, 0, 1);
    const cv::Matx<double, 1, 5> d(kK1, kK2, 0, 0, 0);
    cv::undistortPoints(
        px, rays_, k, d, cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-10));
  }

  cv::Mat render(const Pose& p) const {
    cv::Matx33d r;
    cv::Rodrigues(cv::Vec3d(p.rx, p.ry, p.rz) * (CV_PI / 180), r);
    const cv::Vec3d centre(p.z * (p.u - kCx) / kFx, p.z * (p.v - kCy) / kFy, p.z);
    const cv::Vec3d t =
        centre - r * cv::Vec3d((kCols - 1) * kSquare / 2, (kRows - 1) * kSquare / 2, 0);
    const cv::Vec3d n = r * cv::Vec3d(0, 0, 1), ex = r * cv::Vec3d(1, 0, 0),
                    ey = r * cv::Vec3d(0, 1, 0);
    cv::Mat img(kH, kW, CV_8U);
    size_t s = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        double sum = 0;
        for (int q = 0; q < kSub * kSub; ++q, ++s) {
          const cv::Vec3d ray(rays_[s].x, rays_[s].y, 1);
          const double lambda = n.dot(t) / n.dot(ray);
          const cv::Vec3d hit = lambda * ray - t;
          sum += shade(hit.dot(ex), hit.dot(ey));
        }
        img.at<uchar>(y, x) = cv::saturate_cast<uchar>(sum / (kSub * kSub));
      }
    return img;
  }

 private:
  // Board coordinates (m, origin at the first inner corner): squares, a white margin, grey.
  static double shade(double bx, double by) {
    const double sx = bx / kSquare, sy = by / kSquare;
    if (sx >= -1 && sx < kCols && sy >= -1 && sy < kRows)
      return (int(std::floor(sx)) + int(std::floor(sy))) % 2 == 0 ? 230 : 25;
    if (sx >= -2 && sx < kCols + 1 && sy >= -2 && sy < kRows + 1) return 230;
    return 120;
  }
  std::vector<cv::Point2d> rays_;
};

class CalibrateBoardCli : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new QString(QString::fromStdString(testing::TempDir()) + "calib_board");
    QDir(*dir_).removeRecursively();
    QDir().mkpath(*dir_);
    good_ = new QStringList;
    corner_ = new QStringList;
    const BoardRenderer r;
    // 12 views over the whole image, tilted up to 30 deg each way.
    const std::vector<Pose> good = {{170, 130, 0.60, 25, -20, 5},   {320, 130, 0.60, 30, 0, -8},
                                    {470, 130, 0.60, 20, 25, 3},    {170, 240, 0.60, -5, -30, 10},
                                    {320, 240, 0.50, 0, 0, 0},      {470, 240, 0.60, 5, 30, -5},
                                    {170, 350, 0.60, -25, -20, 0},  {320, 350, 0.60, -30, 5, 6},
                                    {470, 350, 0.60, -20, 25, -4},  {320, 240, 0.45, 20, 20, 15},
                                    {320, 240, 0.55, -20, 25, -12}, {300, 220, 0.70, 10, -25, 30}};
    for (size_t i = 0; i < good.size(); ++i) *good_ << save(r.render(good[i]), "view", int(i));
    // 9 views all in the image's top-left cell (small, far).
    for (int i = 0; i < 9; ++i) {
      const Pose p{100.0 + 8 * (i % 3),  80.0 + 6 * (i / 3),   1.1,
                   20.0 * ((i % 3) - 1), 20.0 * ((i / 3) - 1), 3.0 * i};
      *corner_ << save(r.render(p), "corner", i);
    }
    blank_ = new QString(save(cv::Mat(kH, kW, CV_8U, cv::Scalar(120)), "blank", 0));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete good_;
    delete corner_;
    delete blank_;
  }

  static QString save(const cv::Mat& img, const char* stem, int i) {
    const QString path = *dir_ + QString("/%1-%2.png").arg(stem).arg(i, 2, 10, QChar('0'));
    EXPECT_TRUE(cv::imwrite(path.toStdString(), img));
    return path;
  }

  static QString* dir_;
  static QStringList* good_;
  static QStringList* corner_;
  static QString* blank_;
};

QString* CalibrateBoardCli::dir_ = nullptr;
QStringList* CalibrateBoardCli::good_ = nullptr;
QStringList* CalibrateBoardCli::corner_ = nullptr;
QString* CalibrateBoardCli::blank_ = nullptr;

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
  ASSERT_NO_THROW(p.loadFile(out.toStdString(), {"camera."}));
  EXPECT_NEAR(p.get("camera.lx"), kFx, 0.005 * kFx);
  EXPECT_NEAR(p.get("camera.ly"), kFy, 0.005 * kFy);
  EXPECT_NEAR(p.get("camera.cx"), kCx, 3.0);
  EXPECT_NEAR(p.get("camera.cy"), kCy, 3.0);
  EXPECT_NEAR(p.get("camera.k1"), kK1, 0.02);
  EXPECT_NEAR(p.get("camera.k2"), kK2, 0.1);
  EXPECT_NEAR(p.get("camera.p1"), 0.0, 0.003);
  EXPECT_NEAR(p.get("camera.p2"), 0.0, 0.003);
  EXPECT_EQ(p.getInt("camera.width"), kW);
  EXPECT_EQ(p.getInt("camera.height"), kH);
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
