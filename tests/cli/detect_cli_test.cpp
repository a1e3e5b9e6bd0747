// visgrasp-cli detect and calibrate: the JSON-lines contract on rendered frames with known
// ground truth, folders, unreadable inputs, and calibration from one view.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "cli_fixture.h"
#include "config/params.h"
#include "sim/render.h"
#include "sim/target_truth.h"
#include "visgrasp_test_paths.h"

namespace visgrasp {
namespace {

// A rendered frame of the default target straight ahead at distance d, and its truth.
TargetTruth renderTo(const std::string& path, double d) {
  ParamSet p;
  const TargetSpec spec = defaultTargetSpec();
  RenderScene scene =
      makeRenderScene(p, spec, 0.0, d, 0.4, spec.can_height - spec.referenceBelowCanTop());
  scene.boxes.clear();
  Renderer r;
  std::mt19937 rng(5);
  cv::Mat img;
  r.render(scene, CameraModel::fromParams(p), Pose{}, RenderOptions::fromParams(p), rng, img);
  cv::imwrite(path, img);
  return targetTruth(spec, scene.placement, Pose{}, CameraModel::fromParams(p));
}

TEST(DetectCli, OneJsonObjectPerFrameWithTheContractFields) {
  const QString dir = QString::fromStdString(testing::TempDir()) + "detect_frames";
  QDir().mkpath(dir);
  const TargetTruth t0 = renderTo((dir + "/a.png").toStdString(), 0.5);
  renderTo((dir + "/b.png").toStdString(), 0.3);
  QFile(dir + "/c.png").remove();
  const auto r = test::runCli({"detect", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  const QList<QByteArray> lines = r.out.trimmed().split('\n');
  ASSERT_EQ(lines.size(), 2);
  const QJsonObject o = QJsonDocument::fromJson(lines[0]).object();
  EXPECT_EQ(o["frame"].toInt(), 0);
  EXPECT_TRUE(o["source"].toString().endsWith("a.png"));
  ASSERT_TRUE(o["far"].isObject());
  const QJsonArray tl = o["far"].toObject()["tl"].toArray();
  const QJsonArray br = o["far"].toObject()["br"].toArray();
  EXPECT_NEAR(tl[0].toDouble(), t0.far.tl.px.x(), 1.5);
  EXPECT_NEAR(tl[1].toDouble(), t0.far.tl.px.y(), 1.5);
  EXPECT_NEAR(br[0].toDouble(), t0.far.br.px.x(), 1.5);
  EXPECT_NEAR(br[1].toDouble(), t0.far.br.px.y(), 1.5);
  EXPECT_EQ(o["id"].toInt(-1), 0);
  EXPECT_NEAR(o["depth_m"].toDouble(), 0.5 * (t0.far.tl.depth + t0.far.br.depth), 0.03);
  EXPECT_TRUE(o.contains("near"));
  EXPECT_GT(o["time_us"].toDouble(), 0.0);
  EXPECT_EQ(QJsonDocument::fromJson(lines[1]).object()["frame"].toInt(), 1);
}

// An OpenCV calibration file's distortion coefficients change the output: on a lens distortion
// image of the outside set the corners stay where they are in the image (tl, br: as without the
// coefficients) and "ideal" holds them undistorted (equal to tl, br without the coefficients).
TEST(DetectCli, DistortionCoefficientsOfAnOpenCVFileReachTheCorners) {
  const QString data = QString(VISGRASP_TEST_DATA_DIR) + "/vision_dev/";
  const QString image = data + "img/far_dist_b2_d00__distortion.png";
  auto far = [&](const QString& camera) {
    const auto r = test::runCli({"detect", "--camera", data + camera, image});
    EXPECT_EQ(r.exit_code, 0) << r.err.toStdString();
    return QJsonDocument::fromJson(r.out.trimmed()).object()["far"].toObject();
  };
  const QJsonObject lens = far("camera_dist_opencv.yaml"), pinhole = far("camera.yaml");
  ASSERT_TRUE(lens.contains("ideal"));
  ASSERT_TRUE(pinhole.contains("ideal"));
  EXPECT_EQ(pinhole["tl"], pinhole["ideal"].toObject()["tl"]);
  const QJsonArray tl = lens["tl"].toArray(), ideal = lens["ideal"].toObject()["tl"].toArray();
  const QJsonArray tl0 = pinhole["tl"].toArray();
  EXPECT_GT(
      std::hypot(tl[0].toDouble() - ideal[0].toDouble(), tl[1].toDouble() - ideal[1].toDouble()),
      0.5);
  EXPECT_NEAR(tl[0].toDouble(), tl0[0].toDouble(), 1.0);
  EXPECT_NEAR(tl[1].toDouble(), tl0[1].toDouble(), 1.0);
}

TEST(DetectCli, UnreadableInputsAreReportedAndSkipped) {
  const QString dir = QString::fromStdString(testing::TempDir());
  renderTo((dir + "good.png").toStdString(), 0.6);
  QFile bad(dir + "bad.png");
  ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
  bad.write("not an image");
  bad.close();
  const auto r = test::runCli({"detect", dir + "bad.png", dir + "good.png", "/nonexistent.png"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.err.contains("bad.png"));
  EXPECT_TRUE(r.err.contains("/nonexistent.png"));
  const QList<QByteArray> lines = r.out.trimmed().split('\n');
  ASSERT_EQ(lines.size(), 1);
  const QJsonObject o = QJsonDocument::fromJson(lines[0]).object();
  EXPECT_TRUE(o["far"].isObject());
  // Empty frame fields are null.
  const auto none = test::runCli({"detect", "--mode", "fast", dir + "good.png"});
  EXPECT_EQ(none.exit_code, 2);
}

TEST(DetectCli, ThesisModeAndNullWhenAbsent) {
  const QString dir = QString::fromStdString(testing::TempDir());
  renderTo((dir + "thesis.png").toStdString(), 0.5);
  cv::imwrite((dir + "blank.png").toStdString(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(90)));
  const auto r =
      test::runCli({"detect", "--mode", "thesis", dir + "thesis.png", dir + "blank.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  const QList<QByteArray> lines = r.out.trimmed().split('\n');
  ASSERT_EQ(lines.size(), 2);
  EXPECT_TRUE(QJsonDocument::fromJson(lines[0]).object()["far"].isObject());
  const QJsonObject blank = QJsonDocument::fromJson(lines[1]).object();
  EXPECT_TRUE(blank["far"].isNull());
  EXPECT_TRUE(blank["near"].isNull());
  EXPECT_TRUE(blank["id"].isNull());
  EXPECT_TRUE(blank["depth_m"].isNull());
}

TEST(CalibrateCli, RecoversLambdaFromOneView) {
  const QString dir = QString::fromStdString(testing::TempDir());
  renderTo((dir + "calib.png").toStdString(), 0.5);
  const QString out = dir + "camera_calib.yaml";
  const auto r =
      test::runCli({"calibrate", "--image", dir + "calib.png", "--distance", "0.5", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err.toStdString();
  ParamSet p;
  p.loadFile(out.toStdString(), {"camera."});
  const CameraModel truth = CameraModel::fromParams(ParamSet());
  EXPECT_NEAR(p.get("camera.lx") / truth.lx, 1.0, 0.02);
  EXPECT_NEAR(p.get("camera.ly") / truth.ly, 1.0, 0.02);
  const auto bad = test::runCli({"calibrate", "--image", dir + "calib.png", "--out", out});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(bad.err.contains("--distance"));
}

}  // namespace
}  // namespace visgrasp
