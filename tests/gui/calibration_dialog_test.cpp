// The calibration dialog's board mode driven offscreen on chessboard views rendered
// independently of the project's code (board_views.h): views collected from the "live source",
// the coverage and running RMS, the saved file loaded through the camera-file loader.
#ifdef VISGRASP_HAVE_APP
#include <gtest/gtest.h>

#include <QPushButton>
#include <QTemporaryDir>

#include "app/calibration_dialog.h"
#include "board_views.h"

namespace {

using namespace visgrasp;
using namespace visgrasp::test;

TEST(CalibrationDialogBoard, CollectsViewsShowsCoverageAndRmsAndSavesALoadableFile) {
  const BoardRenderer r;
  std::vector<cv::Mat> frames;
  for (const test::Pose& p : coveringPoses()) frames.push_back(r.render(p));
  cv::Mat current;  // the "live source": the frame latest() hands out
  auto latest = [&]() -> SnapshotPtr {
    if (current.empty()) return nullptr;
    auto s = std::make_shared<EngineSnapshot>();
    s->frame = current;
    return s;
  };
  app::CalibrationDialog d(latest, [] { return ParamSet(); });
  d.showBoardMode();
  auto button = [&](const QString& text) {
    for (QPushButton* b : d.findChildren<QPushButton*>())
      if (b->text() == text && b->isEnabled()) return b;
    return static_cast<QPushButton*>(nullptr);
  };

  EXPECT_FALSE(d.addView());
  EXPECT_TRUE(d.boardStatus().contains("No frame yet")) << d.boardStatus().toStdString();
  current = cv::Mat(kH, kW, CV_8U, cv::Scalar(120));  // no board
  EXPECT_FALSE(d.addView());
  EXPECT_TRUE(d.boardStatus().contains("No 9x6 chessboard found")) << d.boardStatus().toStdString();

  // The top row's three views: the top cells are covered, nothing is calibrated yet.
  for (int i = 0; i < 3; ++i) {
    current = frames[size_t(i)];
    ASSERT_NE(button("Add view"), nullptr);
    button("Add view")->click();
  }
  EXPECT_EQ(d.viewCount(), 3);
  const vision::Coverage top = d.coverage();
  EXPECT_TRUE(top.cells[0] && top.cells[1] && top.cells[2]);
  EXPECT_FALSE(top.cells[6] || top.cells[7] || top.cells[8]);
  EXPECT_FALSE(d.boardCalibration().ok);
  EXPECT_TRUE(d.boardStatus().contains("At least 8")) << d.boardStatus().toStdString();
  EXPECT_EQ(button("Save calibration file…"), nullptr);  // disabled

  // Automatic collection adds a view only when the board has moved.
  current = frames[2];
  EXPECT_FALSE(d.addView(/*only_new=*/true));
  EXPECT_EQ(d.viewCount(), 3);
  for (size_t i = 3; i < 9; ++i) {  // the other grid positions: moved
    current = frames[i];
    EXPECT_TRUE(d.addView(/*only_new=*/true)) << i;
  }
  // The last three sit near the centre view, tilted: by hand.
  for (size_t i = 9; i < frames.size(); ++i) {
    current = frames[i];
    button("Add view")->click();
  }
  EXPECT_EQ(d.viewCount(), 12);
  EXPECT_EQ(d.coverage().reached(), 9);
  const vision::BoardCalibration& c = d.boardCalibration();
  ASSERT_TRUE(c.ok);
  EXPECT_LT(c.rms, 0.5);
  EXPECT_TRUE(d.boardStatus().contains("RMS reprojection error")) << d.boardStatus().toStdString();
  EXPECT_NE(button("Save calibration file…"), nullptr);

  // Apply hands the engine the calibrated camera.
  ParamSet applied;
  QObject::connect(&d, &app::CalibrationDialog::apply, [&](const ParamSet& p) { applied = p; });
  button("Apply to engine")->click();  // the board page's (the one-view page's is disabled)
  EXPECT_NEAR(applied.get("camera.lx"), kFx, 0.005 * kFx);
  EXPECT_NEAR(applied.get("camera.k1"), kK1, 0.02);

  // The saved file, through the project's camera-file loader.
  QTemporaryDir dir;
  const QString path = dir.filePath("camera.yaml");
  ASSERT_TRUE(d.saveBoardFile(path));
  ParamSet p;
  ASSERT_NO_THROW(p.loadFile(path.toStdString(), {"camera."}));
  EXPECT_NEAR(p.get("camera.lx"), kFx, 0.005 * kFx);
  EXPECT_NEAR(p.get("camera.ly"), kFy, 0.005 * kFy);
  EXPECT_NEAR(p.get("camera.cx"), kCx, 3.0);
  EXPECT_NEAR(p.get("camera.cy"), kCy, 3.0);
  EXPECT_NEAR(p.get("camera.k1"), kK1, 0.02);
  EXPECT_EQ(p.getInt("camera.width"), kW);

  // Another board clears the views.
  d.setBoard({7, 5, 0.03});
  EXPECT_EQ(d.viewCount(), 0);
  EXPECT_FALSE(d.boardCalibration().ok);
}

}  // namespace
#endif
