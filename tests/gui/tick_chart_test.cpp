// TickChart: axes that map data where they must (v down, equal aspect), the rolling window,
// batched replots, pause, log scale, and PNG export of the six run figures.
#include <gtest/gtest.h>

#include <QDir>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QImage>
#include <QLineSeries>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QValueAxis>
#include <memory>

#include "gui/synthetic_run.h"
#include "plot/run_figures.h"
#include "plot/tick_chart.h"

namespace visgrasp::plot {
namespace {

// A chart laid out in its own scene at a given size, as a view or the exporter would.
struct LaidOut {
  QGraphicsScene scene;
  std::unique_ptr<TickChart> chart;
  LaidOut(ChartKind kind, QSize size) : chart(std::make_unique<TickChart>(kind)) {
    scene.addItem(chart.get());
    chart->setGeometry(QRectF(QPointF(0, 0), QSizeF(size)));
  }
  ~LaidOut() { scene.removeItem(chart.get()); }
  void settle() {
    for (int i = 0; i < 3; ++i) {
      chart->layout()->activate();
      QCoreApplication::sendPostedEvents();
    }
  }
};

TickRecord recordAt(double t) {
  TickRecord r;
  r.time = t;
  r.u = Command(0.1 * t, -0.05 * t, 0.02, -0.02);
  r.error_norm1 = 100.0 * std::exp(-t);
  r.far_found = true;
  r.far = Eigen::Vector4d(100 + t, 200 - t, 300 + t, 400 - t);
  r.base = {0.01 * t, 0.1 * t, 0.0};
  return r;
}

// Share of pixels within `tol` of a colour.
double shareOfColor(const QImage& img, QColor c, int tol) {
  long n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QColor p = img.pixelColor(x, y);
      if (std::abs(p.red() - c.red()) <= tol && std::abs(p.green() - c.green()) <= tol &&
          std::abs(p.blue() - c.blue()) <= tol)
        ++n;
    }
  return double(n) / (img.width() * img.height());
}

TEST(TickChart, FeatureChartPutsTheImageOriginTopLeftWithVPointingDown) {
  LaidOut l(ChartKind::Features, {800, 700});
  l.chart->setImageSize({640, 480});
  l.chart->setRecords(testing::syntheticApproach().ticks);
  l.settle();
  QXYSeries* s = l.chart->seriesOf(TickChart::tr("far TL"));
  ASSERT_NE(s, nullptr);
  const QRectF area = l.chart->plotArea();
  ASSERT_GT(area.width(), 300);
  const QPointF origin = l.chart->mapToPosition({0, 0}, s);
  EXPECT_NEAR(origin.x(), area.left(), 0.5);
  EXPECT_NEAR(origin.y(), area.top(), 0.5);
  const QPointF corner = l.chart->mapToPosition({640, 480}, s);
  EXPECT_NEAR(corner.x(), area.right(), 0.5);
  EXPECT_NEAR(corner.y(), area.bottom(), 0.5);
  const QPointF p = l.chart->mapToPosition({160, 360}, s);  // a quarter right, 3/4 down
  EXPECT_NEAR(p.x(), area.left() + 0.25 * area.width(), 0.5);
  EXPECT_NEAR(p.y(), area.top() + 0.75 * area.height(), 0.5);
}

TEST(TickChart, PathChartHasEqualAspectWithForwardUp) {
  LaidOut l(ChartKind::Path, {900, 500});  // a wide chart for a path that is mostly forward
  const auto run = testing::syntheticApproach();
  l.chart->setTarget(QPointF(run.target_x, run.target_z));
  l.chart->setRecords(run.ticks);
  l.settle();
  QXYSeries* s = l.chart->seriesOf(TickChart::tr("start"));
  ASSERT_NE(s, nullptr);
  const QPointF a = l.chart->mapToPosition({0.0, 0.0}, s);
  const QPointF b = l.chart->mapToPosition({1.0, 1.0}, s);
  EXPECT_GT(b.x() - a.x(), 10.0);                  // x lateral to the right
  EXPECT_GT(a.y() - b.y(), 10.0);                  // z forward upwards
  EXPECT_NEAR(b.x() - a.x(), a.y() - b.y(), 1.0);  // one metre is as long both ways
  // Everything is inside: the start and the target.
  const QRectF area = l.chart->plotArea().adjusted(-0.5, -0.5, 0.5, 0.5);
  EXPECT_TRUE(area.contains(a));
  EXPECT_TRUE(area.contains(l.chart->mapToPosition({run.target_x, run.target_z}, s)));
}

TEST(TickChart, VelocityCommandsUseTheirOwnAxes) {
  LaidOut l(ChartKind::Velocities, {800, 500});
  std::vector<TickRecord> run;
  for (int i = 0; i <= 10; ++i) {
    TickRecord r;
    r.time = i;
    r.u = Command(0.01 * i, 0.5 * i, 0, 0);  // m/s up to 0.1, rad/s up to 5
    run.push_back(r);
  }
  l.chart->setRecords(run);
  l.settle();
  const QRectF area = l.chart->plotArea();
  // The largest value of each series is near the top of the plot: each follows its own axis.
  QXYSeries* v = l.chart->seriesOf(TickChart::tr("v_B"));
  QXYSeries* w = l.chart->seriesOf(TickChart::tr("ω_B"));
  ASSERT_TRUE(v && w);
  const double top_v = l.chart->mapToPosition({10, 0.1}, v).y();
  const double top_w = l.chart->mapToPosition({10, 5.0}, w).y();
  EXPECT_LT(top_v - area.top(), 0.15 * area.height());
  EXPECT_LT(top_w - area.top(), 0.15 * area.height());
  EXPECT_GT(l.chart->mapToPosition({0, 0.0}, v).y() - area.top(), 0.8 * area.height());
}

TEST(TickChart, RollingWindowShowsTheLastSecondsAndScrollsTheTimeAxis) {
  TickChart chart(ChartKind::Error);
  chart.setLogScale(false);
  chart.setTimeWindow(2.0);
  const double dt = 1.0 / 30;
  for (int i = 0; i <= 300; ++i) chart.append(recordAt(i * dt));
  chart.replot();
  const QString name = TickChart::tr("‖f_d − f‖₁");
  QXYSeries* s = chart.seriesOf(name);
  ASSERT_NE(s, nullptr);
  // Points within [10 - 2, 10] s: 61 (t = 8.0 .. 10.0).
  EXPECT_EQ(s->count(), 61);
  EXPECT_EQ(chart.pointCount(name), 61);
  EXPECT_GE(s->at(0).x(), 10.0 - 2.0 - 1e-9);
  EXPECT_NEAR(s->at(s->count() - 1).x(), 10.0, 1e-9);
  auto* x = qobject_cast<QValueAxis*>(chart.axes(Qt::Horizontal).front());
  ASSERT_NE(x, nullptr);
  EXPECT_NEAR(x->min(), 8.0, 1e-9);
  EXPECT_NEAR(x->max(), 10.0, 1e-9);

  chart.setTimeWindow(0.0);  // the whole run, the points before the window included
  for (int i = 301; i <= 330; ++i) chart.append(recordAt(i * dt));
  chart.replot();
  EXPECT_EQ(s->count(), 331);
}

TEST(TickChart, AppendsAreBatchedIntoOneTimedReplot) {
  TickChart chart(ChartKind::Velocities);
  QSignalSpy spy(&chart, &TickChart::replotted);
  for (int i = 0; i < 100; ++i) chart.append(recordAt(i * 0.01));
  QXYSeries* s = chart.seriesOf(TickChart::tr("v_B"));
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->count(), 0);  // nothing drawn per point
  ASSERT_TRUE(spy.wait(2000));
  EXPECT_EQ(spy.count(), 1);
  EXPECT_EQ(s->count(), 100);
}

TEST(TickChart, PauseFreezesTheDisplayButKeepsTheData) {
  TickChart chart(ChartKind::Joints);
  chart.setPaused(true);
  for (int i = 0; i < 50; ++i) chart.append(recordAt(i * 0.1));
  chart.replot();
  QXYSeries* s = chart.seriesOf(TickChart::tr("θ1"));
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->count(), 0);
  EXPECT_EQ(chart.pointCount(TickChart::tr("θ1")), 50);
  chart.setPaused(false);
  EXPECT_EQ(s->count(), 50);
}

TEST(TickChart, LogErrorAxisSkipsZeroErrorsThatTheLinearAxisShows) {
  std::vector<TickRecord> run;
  for (int i = 0; i < 10; ++i) {
    TickRecord r = recordAt(i);
    r.error_norm1 = i < 8 ? 100.0 / (i + 1) : 0.0;
    run.push_back(r);
  }
  TickChart chart(ChartKind::Error);
  chart.setRecords(run);
  const QString name = TickChart::tr("‖f_d − f‖₁");
  ASSERT_EQ(chart.axes(Qt::Vertical).front()->type(), QAbstractAxis::AxisTypeLogValue);
  EXPECT_EQ(chart.seriesOf(name)->count(), 8);
  chart.setLogScale(false);
  chart.replot();
  ASSERT_EQ(chart.axes(Qt::Vertical).size(), 1);
  EXPECT_EQ(chart.axes(Qt::Vertical).front()->type(), QAbstractAxis::AxisTypeValue);
  EXPECT_EQ(chart.seriesOf(name)->count(), 10);
}

TEST(TickChart, PathIsSplitByBehaviourWithOneLegendEntryEach) {
  TickChart chart(ChartKind::Path);
  chart.setRecords(testing::syntheticApproach().ticks);
  QStringList names;
  for (QAbstractSeries* s : chart.series())
    if (s->type() == QAbstractSeries::SeriesTypeLine) names << s->name();
  // approach far, approach near, grasp, done: each joined to the one before.
  ASSERT_EQ(names.size(), 4) << names.join(", ").toStdString();
  auto* a = static_cast<QLineSeries*>(chart.series()[int(chart.series().size()) - 2]);
  auto* b = static_cast<QLineSeries*>(chart.series()[int(chart.series().size()) - 1]);
  EXPECT_EQ(a->at(a->count() - 1), b->at(0));
}

TEST(TickChartView, RubberBandZoomStopsFollowingAndRightClickResumes) {
  auto* chart = new TickChart(ChartKind::Error);  // owned by the view
  chart->setLogScale(false);
  TickChartView view(chart);
  view.resize(800, 500);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  for (int i = 0; i <= 100; ++i) chart->append(recordAt(i * 0.1));
  chart->replot();
  auto* x = qobject_cast<QValueAxis*>(chart->axes(Qt::Horizontal).front());
  ASSERT_NEAR(x->max(), 10.0, 1e-9);
  // Drag a rubber band over the middle of the plot.
  const QRectF area = chart->plotArea();
  const QPoint from = view.mapFromScene(area.center() - QPointF(100, 60));
  const QPoint to = view.mapFromScene(area.center() + QPointF(100, 60));
  QTest::mousePress(view.viewport(), Qt::LeftButton, {}, from);
  QTest::mouseMove(view.viewport(), from + QPoint(50, 30));
  QTest::mouseMove(view.viewport(), to);
  QTest::mouseRelease(view.viewport(), Qt::LeftButton, {}, to);
  EXPECT_TRUE(chart->isZoomed());
  EXPECT_FALSE(chart->isFollowing());
  const double zoomed_max = x->max();
  EXPECT_LT(zoomed_max, 9.0);
  EXPECT_GT(x->min(), 1.0);
  // New data do not move the zoomed axes.
  for (int i = 101; i <= 150; ++i) chart->append(recordAt(i * 0.1));
  chart->replot();
  EXPECT_DOUBLE_EQ(x->max(), zoomed_max);
  // Right click: follow the data again.
  QTest::mouseClick(view.viewport(), Qt::RightButton, {}, view.mapFromScene(area.center()));
  EXPECT_TRUE(chart->isFollowing());
  EXPECT_NEAR(x->max(), 15.0, 1e-9);
}

TEST(SaveChartPng, RendersAChartOfTheRequestedSizeWithItsData) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  TickChart chart(ChartKind::Features);
  chart.setRecords(testing::syntheticApproach().ticks);
  const QString path = dir.filePath("f.png");
  QString error;
  ASSERT_TRUE(saveChartPng(&chart, path, {700, 600}, &error)) << error.toStdString();
  const QImage img(path);
  ASSERT_EQ(img.size(), QSize(700, 600));
  EXPECT_GT(shareOfColor(img, Qt::white, 8), 0.5);                 // white background
  EXPECT_LT(shareOfColor(img, Qt::white, 8), 0.97);                // but not blank
  EXPECT_GT(shareOfColor(img, QColor(31, 119, 180), 30), 0.0005);  // the far top-left trace
  // The chart is still usable afterwards (not owned by the exporter's scene).
  EXPECT_EQ(chart.scene(), nullptr);
  EXPECT_FALSE(saveChartPng(&chart, path, {0, 10}, &error));
  EXPECT_TRUE(error.contains("size")) << error.toStdString();
  EXPECT_FALSE(saveChartPng(&chart, "/proc/visgrasp/none.png", {100, 100}, &error));
  EXPECT_TRUE(error.contains("/proc/visgrasp/none.png")) << error.toStdString();
}

TEST(WriteRunFigures, WritesTheSixFiguresOfARun) {
  const auto run = testing::syntheticApproach();
  RunFigureInfo info;
  info.image_size = {run.cam.width, run.cam.height};
  info.target_xz = QPointF(run.target_x, run.target_z);
  info.title = "synthetic approach";
  QTemporaryDir tmp;
  ASSERT_TRUE(tmp.isValid());
  // VISGRASP_FIGURE_DIR keeps the figures for a person to look at.
  const QString dir = qEnvironmentVariableIsSet("VISGRASP_FIGURE_DIR")
                          ? qEnvironmentVariable("VISGRASP_FIGURE_DIR")
                          : tmp.filePath("figures");
  QString error;
  ASSERT_TRUE(writeRunFigures(run.ticks, info, dir, &error)) << error.toStdString();
  for (const char* name : {"features", "velocities", "path", "joints", "depth", "error"}) {
    const QImage img(QDir(dir).filePath(QString(name) + ".png"));
    ASSERT_FALSE(img.isNull()) << name;
    EXPECT_GT(img.width(), 400) << name;
    EXPECT_LT(shareOfColor(img, Qt::white, 8), 0.97) << name;
  }
  EXPECT_FALSE(writeRunFigures({}, info, dir, &error));
  EXPECT_TRUE(error.contains("no ticks")) << error.toStdString();
}

}  // namespace
}  // namespace visgrasp::plot
