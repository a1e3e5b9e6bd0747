#pragma once
// The fixture of the calibrate --board suites (tests/cli): rendered views saved as PNG files into
// one temporary folder per process (ctest runs each case of a suite in a process of its own, and
// at the same time); good_ holds the views a calibration takes.
#include <gtest/gtest.h>

#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "board_views.h"
#include "config/params.h"

namespace visgrasp::test {

class BoardViewsCli : public testing::Test {
 protected:
  // A suite's SetUpTestSuite makes the folder first, then saves its views into it.
  static void makeFolder() {
    tmp_ = std::make_unique<QTemporaryDir>();
    dir_ = std::make_unique<QString>(tmp_->path());
    good_ = std::make_unique<QStringList>();
  }
  static void TearDownTestSuite() {
    good_.reset();
    dir_.reset();
    tmp_.reset();
  }

  // Writes `img` as DIR/STEM-II.png and gives its path.
  static QString save(const cv::Mat& img, const char* stem, int i) {
    const QString path = *dir_ + QString("/%1-%2.png").arg(stem).arg(i, 2, 10, QChar('0'));
    EXPECT_TRUE(cv::imwrite(path.toStdString(), img));
    return path;
  }

  // The written file, through the project's camera-file loader, holds the intrinsics and the
  // distortion the views were rendered with (focal within 0.5 %, k1 within 0.02).
  static void expectTheRenderedCamera(const QString& file, ParamSet* p) {
    ASSERT_NO_THROW(p->loadFile(file.toStdString(), {"camera."}));
    EXPECT_NEAR(p->get("camera.lx"), kFx, 0.005 * kFx);
    EXPECT_NEAR(p->get("camera.ly"), kFy, 0.005 * kFy);
    EXPECT_NEAR(p->get("camera.cx"), kCx, 3.0);
    EXPECT_NEAR(p->get("camera.cy"), kCy, 3.0);
    EXPECT_NEAR(p->get("camera.k1"), kK1, 0.02);
    EXPECT_NEAR(p->get("camera.k2"), kK2, 0.1);
    EXPECT_NEAR(p->get("camera.p1"), 0.0, 0.003);
    EXPECT_NEAR(p->get("camera.p2"), 0.0, 0.003);
    EXPECT_EQ(p->getInt("camera.width"), kW);
    EXPECT_EQ(p->getInt("camera.height"), kH);
  }

  static inline std::unique_ptr<QTemporaryDir> tmp_;
  static inline std::unique_ptr<QString> dir_;
  static inline std::unique_ptr<QStringList> good_;
};

}  // namespace visgrasp::test
