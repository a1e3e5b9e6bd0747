// VideoView: letterbox mapping, picking desired features by clicks and by a drag at the right
// image pixels, letterbox clicks ignored, the cursor readout, and cv::Mat wrapping without copy.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <opencv2/core.hpp>

#include "gui/synthetic_run.h"
#include "plot/video_view.h"

namespace visgrasp::plot {
namespace {

using FeatureSet = VideoView::FeatureSet;

// A 640x480 grey frame with grey(u, v) = (u + 2 v) mod 256.
QImage gradientFrame() {
  QImage img(640, 480, QImage::Format_Grayscale8);
  for (int v = 0; v < img.height(); ++v)
    for (int u = 0; u < img.width(); ++u) img.scanLine(v)[u] = uchar((u + 2 * v) % 256);
  return img;
}

// The letterbox geometry worked out by hand: a 640x480 frame in 1000x500 is scaled by 500/480
// and centred, leaving bars of (1000 - 640 s) / 2 left and right.
constexpr double kScale = 500.0 / 480.0;
constexpr double kBar = (1000.0 - 640.0 * kScale) / 2.0;
QPointF expectedImagePoint(QPoint w) {
  return {(w.x() - kBar) / kScale - 0.5, w.y() / kScale - 0.5};
}

class VideoViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    view.resize(1000, 500);
    view.setFrame(gradientFrame());
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    ASSERT_EQ(view.size(), QSize(1000, 500));
  }
  VideoView view;
};

void expectNear(const QPointF& a, const QPointF& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
}

TEST_F(VideoViewTest, LetterboxKeepsTheAspectRatioWithBarsLeftAndRight) {
  const QRectF r = view.imageRect();
  EXPECT_NEAR(r.left(), kBar, 1e-9);
  EXPECT_NEAR(r.top(), 0.0, 1e-9);
  EXPECT_NEAR(r.width(), 640 * kScale, 1e-9);
  EXPECT_NEAR(r.height(), 500.0, 1e-9);
  // The principal point of the default camera (319.5, 239.5) is the widget's centre.
  expectNear(view.imageToWidget({319.5, 239.5}), {500.0, 250.0});
  // Round trip, and nothing in the bars.
  for (const QPointF w : {QPointF(200, 10), QPointF(500, 250), QPointF(830, 499)})
    expectNear(view.imageToWidget(*view.widgetToImage(w)), w);
  EXPECT_FALSE(view.widgetToImage({kBar - 1.0, 250}));
  EXPECT_FALSE(view.widgetToImage({1000 - kBar + 1.0, 250}));
}

TEST_F(VideoViewTest, TwoClicksSetTheDesiredFeaturesInImagePixels) {
  QSignalSpy spy(&view, &VideoView::desiredPicked);
  view.beginPick(FeatureSet::Near);
  const QPoint tl(300, 100), br(700, 400);
  QTest::mouseClick(&view, Qt::LeftButton, {}, tl);
  EXPECT_EQ(spy.count(), 0);
  QTest::mouseClick(&view, Qt::LeftButton, {}, br);
  ASSERT_EQ(spy.count(), 1);
  const QRectF rect = spy.at(0).at(0).toRectF();
  expectNear(rect.topLeft(), expectedImagePoint(tl));
  expectNear(rect.bottomRight(), expectedImagePoint(br));
  EXPECT_EQ(spy.at(0).at(1).value<FeatureSet>(), FeatureSet::Near);
  EXPECT_FALSE(view.picking());
}

TEST_F(VideoViewTest, ClicksInTheLetterboxBarsAreIgnored) {
  QSignalSpy spy(&view, &VideoView::desiredPicked);
  view.beginPick(FeatureSet::Far);
  QTest::mouseClick(&view, Qt::LeftButton, {}, QPoint(40, 250));   // left bar
  QTest::mouseClick(&view, Qt::LeftButton, {}, QPoint(960, 250));  // right bar
  EXPECT_EQ(spy.count(), 0);
  ASSERT_TRUE(view.picking());
  // The bar clicks set no corner: the next two clicks in the frame make the rectangle.
  const QPoint tl(250, 60), br(600, 300);
  QTest::mouseClick(&view, Qt::LeftButton, {}, tl);
  QTest::mouseClick(&view, Qt::LeftButton, {}, br);
  ASSERT_EQ(spy.count(), 1);
  const QRectF rect = spy.at(0).at(0).toRectF();
  expectNear(rect.topLeft(), expectedImagePoint(tl));
  expectNear(rect.bottomRight(), expectedImagePoint(br));
  EXPECT_EQ(spy.at(0).at(1).value<FeatureSet>(), FeatureSet::Far);
}

TEST_F(VideoViewTest, ADraggedRectangleSetsTheDesiredFeatures) {
  QSignalSpy spy(&view, &VideoView::desiredPicked);
  view.beginPick(FeatureSet::Far);
  const QPoint from(620, 420), to(260, 80);  // dragged from bottom-right to top-left
  QTest::mousePress(&view, Qt::LeftButton, {}, from);
  QTest::mouseMove(&view, QPoint(500, 300));
  QTest::mouseMove(&view, to);
  QTest::mouseRelease(&view, Qt::LeftButton, {}, to);
  ASSERT_EQ(spy.count(), 1);
  const QRectF rect = spy.at(0).at(0).toRectF();
  expectNear(rect.topLeft(), expectedImagePoint(to));
  expectNear(rect.bottomRight(), expectedImagePoint(from));
}

TEST_F(VideoViewTest, ADragThatEndsInABarStopsAtTheImageEdge) {
  QSignalSpy spy(&view, &VideoView::desiredPicked);
  view.beginPick(FeatureSet::Near);
  QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(400, 100));
  QTest::mouseMove(&view, QPoint(700, 300));
  QTest::mouseMove(&view, QPoint(990, 300));
  QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(990, 300));
  ASSERT_EQ(spy.count(), 1);
  const QRectF rect = spy.at(0).at(0).toRectF();
  EXPECT_NEAR(rect.right(), 639.5, 1e-9);  // the right edge of the last column
  EXPECT_NEAR(rect.bottom(), expectedImagePoint({990, 300}).y(), 1e-9);
}

TEST_F(VideoViewTest, CursorReadoutGivesThePixelAndItsGreyValue) {
  QSignalSpy spy(&view, &VideoView::cursorPixel);
  // The centre of pixel (100, 50) in widget coordinates, worked out by hand.
  const QPoint w(int(std::lround(kBar + 100.5 * kScale)), int(std::lround(50.5 * kScale)));
  QTest::mouseMove(&view, w);
  ASSERT_GE(spy.count(), 1);
  EXPECT_EQ(spy.last().at(0).toPoint(), QPoint(100, 50));
  EXPECT_EQ(spy.last().at(1).toInt(), (100 + 2 * 50) % 256);
  EXPECT_EQ(view.greyAt({639, 479}), (639 + 2 * 479) % 256);
  EXPECT_FALSE(view.greyAt({640, 0}));
  QSignalSpy left(&view, &VideoView::cursorLeftImage);
  QTest::mouseMove(&view, QPoint(30, 250));
  EXPECT_EQ(left.count(), 1);
}

TEST_F(VideoViewTest, OverlayLayersCanBeSwitchedOff) {
  QImage black(640, 480, QImage::Format_Grayscale8);
  black.fill(0);
  view.setFrame(black);
  VideoOverlay o;
  o.far = Eigen::Vector4d(100, 100, 500, 100);
  o.desired_far = Eigen::Vector4d(100, 300, 500, 300);  // vectors straight down
  view.setOverlay(o);
  view.setLayers(VideoView::ErrorVectors);
  const QPoint mid = view.imageToWidget({100, 200}).toPoint();  // halfway along the first
  EXPECT_GT(qGray(view.grab().toImage().pixel(mid)), 128);
  view.setLayerVisible(VideoView::ErrorVectors, false);
  EXPECT_EQ(qGray(view.grab().toImage().pixel(mid)), 0);
}

TEST(MatToQImage, WrapsGreyAndColourMatsWithoutCopying) {
  cv::Mat grey(48, 64, CV_8UC1);
  for (int v = 0; v < grey.rows; ++v)
    for (int u = 0; u < grey.cols; ++u) grey.at<uchar>(v, u) = uchar(u + v);
  const QImage g = matToQImage(grey);
  ASSERT_EQ(g.format(), QImage::Format_Grayscale8);
  EXPECT_EQ(g.constBits(), grey.data);
  EXPECT_EQ(qGray(g.pixel(10, 20)), 30);

  QImage c;
  const uchar* data = nullptr;
  {
    cv::Mat bgr(30, 40, CV_8UC3, cv::Scalar(10, 20, 30));  // B, G, R
    data = bgr.data;
    c = matToQImage(bgr);
  }  // the Mat header is gone; the QImage keeps the pixels alive
  EXPECT_EQ(c.constBits(), data);
  EXPECT_EQ(c.pixelColor(5, 5), QColor(30, 20, 10));

  // A region of interest: rows are strided, still no copy.
  cv::Mat big(100, 100, CV_8UC3, cv::Scalar(1, 2, 3));
  const cv::Mat roi = big(cv::Rect(10, 20, 30, 40));
  const QImage r = matToQImage(roi);
  EXPECT_EQ(r.size(), QSize(30, 40));
  EXPECT_EQ(r.constBits(), roi.data);
  EXPECT_EQ(r.bytesPerLine(), qsizetype(big.step[0]));

  EXPECT_TRUE(matToQImage(cv::Mat()).isNull());
  EXPECT_TRUE(matToQImage(cv::Mat(4, 4, CV_32FC1)).isNull());
}

TEST(VideoOverlay, TakesTheDesiredFeaturesOfTheSetInUse) {
  TickRecord r;
  r.behavior = Behavior::ApproachNear;
  r.near_found = true;
  r.near = Eigen::Vector4d(1, 2, 3, 4);
  r.features = r.near;
  r.desired = Eigen::Vector4d(5, 6, 7, 8);
  r.depth_est = Eigen::Vector2d(0.4, 0.6);
  const VideoOverlay o = VideoOverlay::fromTick(r);
  EXPECT_FALSE(o.desired_far.allFinite());
  EXPECT_EQ(o.desired_near, r.desired);
  EXPECT_FALSE(o.far.allFinite());
  EXPECT_DOUBLE_EQ(o.depth, 0.5);
  EXPECT_EQ(o.behavior, "approach_near");
}

// Not a check: with VISGRASP_FIGURE_DIR set, writes the view with every overlay for a person.
TEST_F(VideoViewTest, GrabWithOverlays) {
  if (!qEnvironmentVariableIsSet("VISGRASP_FIGURE_DIR"))
    GTEST_SKIP() << "VISGRASP_FIGURE_DIR unset";
  const auto run = testing::syntheticApproach();
  TickRecord r = run.ticks[run.ticks.size() / 3];
  QImage frame(640, 480, QImage::Format_Grayscale8);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
      frame.scanLine(v)[u] = uchar(90 + 60 * std::sin(u * 0.02) * std::cos(v * 0.015));
  view.setFrame(frame);
  VideoOverlay o = VideoOverlay::fromTick(r);
  o.near = Eigen::Vector4d(300, 250, 340, 290);
  o.desired_near = Eigen::Vector4d(280, 200, 360, 280);
  o.detected_id = 5;
  for (int i = 0; i < 12; ++i) o.candidates.emplace_back(60 + 45 * i, 420 - 17 * (i % 4));
  view.setOverlay(o);
  QTest::mouseMove(&view, view.imageToWidget({200, 150}).toPoint());
  view.beginPick(FeatureSet::Near);
  QTest::mouseClick(&view, Qt::LeftButton, {}, view.imageToWidget({420, 90}).toPoint());
  QTest::mouseMove(&view, view.imageToWidget({520, 160}).toPoint());
  const QString dir = qEnvironmentVariable("VISGRASP_FIGURE_DIR");
  EXPECT_TRUE(view.grab().save(dir + "/view.png"));
}


// The pick prompt (top right) never covers the info box (top left): in a view too narrow for
// both side by side it goes below it. Drawn over a uniform grey frame, each translucent box
// darkens the grey once: a pixel darkened twice would be where they overlap.
TEST(VideoViewPrompt, ThePickPromptIsNeverDrawnOverTheInfoBox) {
  VideoView view;
  view.resize(520, 420);
  QImage grey(640, 480, QImage::Format_Grayscale8);
  grey.fill(128);
  view.setFrame(grey);
  VideoOverlay o;
  o.detected_id = 3;
  o.depth = 1.234;
  o.behavior = "approach far";
  o.status = "ok";
  view.setOverlay(o);
  view.setLayerVisible(VideoView::InfoText, true);
  view.beginPick(FeatureSet::Far);
  const QImage img = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
  const QRectF frame = view.imageRect();
  int once = 0, twice = 0, once_left = 0, once_right = 0;
  for (int y = int(frame.top()) + 1; y < int(frame.bottom()) - 1; ++y)
    for (int x = int(frame.left()) + 1; x < int(frame.right()) - 1; ++x) {
      const int g = qGray(img.pixel(x, y));
      if (g < 25) ++twice;  // 128 x 85/255 = 43 once; 14 twice
      if (g >= 35 && g <= 50) {
        ++once;
        (x < view.width() / 4 ? once_left : once_right) += y < 40;
      }
    }
  EXPECT_EQ(twice, 0) << "the prompt is drawn over the info box";
  EXPECT_GT(once_left, 200) << "no info box at the top left";
  EXPECT_GT(once, 4000) << "the prompt box is missing";
  // Where the prompt went instead: the right part of the top rows is the info box's height
  // free, the prompt below (its box starts under the info box's bottom).
  int info_bottom = 0;
  for (int y = 0; y < img.height(); ++y) {
    const int g = qGray(img.pixel(int(frame.left()) + 10, y));
    if (g >= 35 && g <= 50) info_bottom = y;
    else if (info_bottom > 0) break;
  }
  ASSERT_GT(info_bottom, 20);
  for (int y = 0; y <= info_bottom; ++y) {
    const int g = qGray(img.pixel(view.width() - 20, y));
    EXPECT_FALSE(g >= 35 && g <= 50) << "the prompt's box beside the info box at row " << y;
  }
}

}  // namespace
}  // namespace visgrasp::plot
