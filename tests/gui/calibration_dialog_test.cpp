// The calibration dialog's board mode driven offscreen on chessboard and ChArUco views rendered
// independently of the project's code (board_views.h): views collected from the "live source",
// the coverage and running RMS, the saved file loaded through the camera-file loader.
#ifdef VISGRASP_HAVE_APP
#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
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
  vision::BoardSpec other;
  other.cols = 7;
  other.rows = 5;
  other.square = 0.03;
  d.setBoard(other);
  EXPECT_EQ(d.viewCount(), 0);
  EXPECT_FALSE(d.boardCalibration().ok);
}

// A ChArUco board chosen in the board tab's fields: partial views are taken, the coverage and
// the running RMS follow, the saved file loads.
TEST(CalibrationDialogBoard, ChArUcoBoardTakesPartialViewsAndSavesALoadableFile) {
  const BoardRenderer r;
  std::vector<cv::Mat> frames;
  for (const test::Pose& p : charucoPoses()) frames.push_back(r.renderCharuco(p));
  cv::Mat current;
  auto latest = [&]() -> SnapshotPtr {
    auto s = std::make_shared<EngineSnapshot>();
    s->frame = current;
    return s;
  };
  app::CalibrationDialog d(latest, [] { return ParamSet(); });
  d.showBoardMode();
  d.show();
  auto button = [&](const QString& text) {
    for (QPushButton* b : d.findChildren<QPushButton*>())
      if (b->text() == text && b->isEnabled()) return b;
    return static_cast<QPushButton*>(nullptr);
  };
  auto label = [&](const QString& text) {
    for (QLabel* l : d.findChildren<QLabel*>())
      if (l->text() == text) return l;
    return static_cast<QLabel*>(nullptr);
  };
  // The board's kind, as a user picks it: the fields follow.
  QComboBox* kind = nullptr;
  for (QComboBox* c : d.findChildren<QComboBox*>())
    if (c->findText("ChArUco") >= 0) kind = c;
  ASSERT_NE(kind, nullptr);
  ASSERT_NE(label("Inner corners across"), nullptr);
  ASSERT_TRUE(label("Marker size") == nullptr || !label("Marker size")->isVisible());
  kind->setCurrentText("ChArUco");
  ASSERT_NE(label("Squares across"), nullptr);
  ASSERT_NE(label("Marker size"), nullptr);
  EXPECT_TRUE(label("Marker size")->isVisible());
  std::string why;
  const auto parsed = vision::parseBoard(kCharucoSpec, &why);
  ASSERT_TRUE(parsed) << why;
  vision::BoardSpec spec = *parsed;
  d.setBoard(spec);
  EXPECT_EQ(d.board().text(), spec.text());

  current = cv::Mat(kH, kW, CV_8U, cv::Scalar(120));  // no board
  EXPECT_FALSE(d.addView());
  EXPECT_TRUE(d.boardStatus().contains("No ChArUco board found")) << d.boardStatus().toStdString();

  // The four partial views in the image's corners: every corner cell covered, too few views.
  for (int i = 0; i < 4; ++i) {
    current = frames[size_t(i)];
    ASSERT_NE(button("Add view"), nullptr);
    button("Add view")->click();
  }
  EXPECT_EQ(d.viewCount(), 4);
  const vision::Coverage corners = d.coverage();
  EXPECT_TRUE(corners.cells[0] && corners.cells[2] && corners.cells[6] && corners.cells[8]);
  EXPECT_FALSE(d.boardCalibration().ok);
  EXPECT_TRUE(d.boardStatus().contains("At least 8")) << d.boardStatus().toStdString();

  // Automatic collection: the same view again is not new, the others are.
  current = frames[3];
  EXPECT_FALSE(d.addView(/*only_new=*/true));
  for (size_t i = 4; i < 9; ++i) {
    current = frames[i];
    EXPECT_TRUE(d.addView(/*only_new=*/true)) << i;
  }
  for (size_t i = 9; i < frames.size(); ++i) {
    current = frames[i];
    button("Add view")->click();
  }
  EXPECT_EQ(d.viewCount(), 12);
  EXPECT_EQ(d.coverage().reached(), 9);
  const vision::BoardCalibration& c = d.boardCalibration();
  ASSERT_TRUE(c.ok) << d.boardStatus().toStdString();
  EXPECT_LT(c.rms, 0.5);
  EXPECT_TRUE(d.boardStatus().contains("RMS reprojection error")) << d.boardStatus().toStdString();

  QTemporaryDir dir;
  const QString path = dir.filePath("camera.yaml");
  ASSERT_NE(button("Save calibration file…"), nullptr);
  ASSERT_TRUE(d.saveBoardFile(path));
  ParamSet p;
  ASSERT_NO_THROW(p.loadFile(path.toStdString(), {"camera."}));
  EXPECT_NEAR(p.get("camera.lx"), kFx, 0.005 * kFx);
  EXPECT_NEAR(p.get("camera.ly"), kFy, 0.005 * kFy);
  EXPECT_NEAR(p.get("camera.k1"), kK1, 0.02);

  // A marker as large as the square is refused with the reason.
  spec.marker = spec.square;
  d.setBoard(spec);
  EXPECT_FALSE(d.addView());
  EXPECT_TRUE(d.boardStatus().contains("marker must be smaller")) << d.boardStatus().toStdString();
}

}  // namespace
#endif
