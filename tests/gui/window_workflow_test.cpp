// The tuner's workflow (issue 17), offscreen against the real engine: nothing the operator did
// is lost (desired features, recordings, a replay's plots), no state is stale (pause, stop,
// restart, plots, a failed source, old errors), and profiles are read as ordinary YAML.
#ifdef VISGRASP_HAVE_APP
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QXYSeries>

#include "app/desired_panel.h"
#include "app/main_window.h"
#include "app/plots_panel.h"
#include "app/replay_bar.h"
#include "app/status_panel.h"
#include "app/tuning_panel.h"
#include "plot/tick_chart.h"
#include "plot/video_view.h"
#include "runtime/frame_source.h"
#include "window_helpers.h"

using visgrasp::app::MainWindow;
using visgrasp::app::WindowOptions;
using namespace visgrasp::testing;

namespace {

class Workflow : public WindowTest {
 protected:
  QTemporaryDir tmp_;
};

// A short simulated run recorded by the engine itself (in this thread).
QString recordDemo(const QString& dir, int ticks) {
  visgrasp::Engine e;
  if (!e.open("sim:" + visgrasp::app::demoScenario(), "sim", visgrasp::Pace::Fast)) return {};
  if (!e.startRecording(dir)) return {};
  for (int i = 0; i < ticks; ++i)
    if (!e.tickOnce()) return {};
  e.stopRecording();
  e.close();
  return dir;
}

// The x values of a chart's channel as drawn.
std::vector<double> drawnTimes(visgrasp::plot::TickChart* chart, const QString& channel) {
  std::vector<double> t;
  for (const QPointF& p : chart->seriesOf(channel)->points()) t.push_back(p.x());
  return t;
}

const QString kErrorChannel = QStringLiteral("‖f_d − f‖₁");

}  // namespace

// ---- work that is lost ----

TEST_F(Workflow, TheOperatorsDesiredFeaturesSurviveOpeningAScenarioWhichOffersItsOwn) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  const auto first = shownTick(w);
  ASSERT_NE(first, nullptr);
  const visgrasp::DesiredFeatures scenario = first->desired;
  ASSERT_TRUE(scenario.hasFar());
  visgrasp::DesiredFeatures mine = scenario;
  mine.far = scenario.far + Eigen::Vector4d(-20, -10, 20, 10);
  w.desiredPanel()->set(mine);
  EXPECT_TRUE(tick(w)->desired.far.isApprox(mine.far));

  // Reopening the scenario keeps the operator's features and offers the scenario's.
  w.openSource("sim:" + visgrasp::app::demoScenario(), "sim", false);
  ASSERT_TRUE(waitOpened(w));
  auto* offer = shownDialog<QMessageBox>(w);
  ASSERT_NE(offer, nullptr) << "the scenario's own features are not offered";
  EXPECT_TRUE(tick(w)->desired.far.isApprox(mine.far)) << "the operator's features were replaced";
  EXPECT_TRUE(w.desiredPanel()->desired().far.isApprox(mine.far));
  QPushButton* use = nullptr;
  for (auto* b : offer->findChildren<QPushButton*>())
    if (b->text() == "Use the source's") use = b;
  ASSERT_NE(use, nullptr);
  use->click();
  EXPECT_TRUE(tick(w)->desired.far.isApprox(scenario.far));
  EXPECT_TRUE(w.desiredPanel()->desired().far.isApprox(scenario.far));
}

TEST_F(Workflow, ARecordedRunBringsTheDesiredFeaturesItServoedTo) {
  const QString run = recordDemo(tmp_.filePath("run"), 30);
  ASSERT_FALSE(run.isEmpty());
  visgrasp::Engine e;
  ASSERT_TRUE(e.open("sim:" + visgrasp::app::demoScenario(), "sim", visgrasp::Pace::Fast));
  ASSERT_TRUE(e.tickOnce());
  const Eigen::Vector4d recorded = e.latest()->desired.far;
  e.close();
  WindowOptions o = demoOptions();
  o.source = "run:" + run;
  MainWindow w(o);
  w.show();
  ASSERT_TRUE(waitOpened(w));
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.shownSnapshot() != nullptr; }, 5000));
  EXPECT_TRUE(w.shownSnapshot()->desired.far.isApprox(recorded))
      << "the replay has no desired features: it would sit idle";
  EXPECT_TRUE(w.desiredPanel()->desired().far.isApprox(recorded));
}

TEST_F(Workflow, TheRecordingStateIsTheEnginesForButtonAndStatusBar) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  w.setRecordingParent(tmp_.path());
  QAction* record = actionNamed(w, "● Record");
  ASSERT_NE(record, nullptr);
  record->trigger();  // no folder dialog: the run goes on meanwhile
  QTest::qWait(50);
  for (QWidget* t : QApplication::topLevelWidgets())
    EXPECT_FALSE(qobject_cast<QDialog*>(t) && t->isVisible()) << "a dialog opened";
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().recording(); }, 5000));
  EXPECT_TRUE(record->isChecked());
  EXPECT_TRUE(w.statusPanel()->recordingText().contains("● REC"));
  EXPECT_TRUE(w.host().recordingDir().startsWith(tmp_.path()));
  // Reopening the source closes the recording: the button and the status bar say so.
  w.openSource("sim:" + visgrasp::app::demoScenario(), "sim", false);
  ASSERT_TRUE(waitOpened(w));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.host().recording(); }, 5000));
  EXPECT_FALSE(record->isChecked());
  EXPECT_FALSE(w.statusPanel()->recordingText().contains("REC"));
  // And Stop does too.
  record->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().recording(); }, 5000));
  actionNamed(w, "Stop")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.host().recording(); }, 5000));
  EXPECT_FALSE(record->isChecked());
  EXPECT_FALSE(w.statusPanel()->recordingText().contains("REC"));
}

TEST_F(Workflow, RecordArmedBeforeStartRecordsFromTheRunsFirstTick) {
  WindowOptions o = demoOptions();
  o.pace = visgrasp::Pace::RealTime;
  MainWindow w(o);
  w.show();
  ASSERT_TRUE(waitOpened(w));
  w.setRecordingParent(tmp_.path());
  actionNamed(w, "Stop")->trigger();  // an ended run: Record arms the next one
  ASSERT_TRUE(w.runEnded());
  actionNamed(w, "● Record")->trigger();
  EXPECT_TRUE(w.recordingArmed());
  EXPECT_TRUE(w.statusPanel()->recordingText().contains("armed"));
  actionNamed(w, "Start")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().recording() && w.host().running(); }, 5000));
  const QString dir = w.host().recordingDir();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return w.shownSnapshot() && w.shownSnapshot()->tick >= 10; }, 10000));
  actionNamed(w, "Stop")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.host().recording(); }, 5000));
  visgrasp::runtime::RunSource run(dir);
  QString error;
  ASSERT_TRUE(run.open(&error)) << error.toStdString();
  ASSERT_FALSE(run.recordedTicks().empty());
  EXPECT_EQ(run.recordedTicks().front().frame, 0) << "the recording missed the run's start";
  EXPECT_DOUBLE_EQ(run.recordedTicks().front().time, 0.0);
}

TEST_F(Workflow, AReplaySeekReplacesThePlottedDataFromThatPoint) {
  const QString run = recordDemo(tmp_.filePath("run"), 40);
  ASSERT_FALSE(run.isEmpty());
  WindowOptions o = demoOptions();
  o.source = "run:" + run;
  MainWindow w(o);
  w.show();
  ASSERT_TRUE(waitOpened(w));
  visgrasp::app::ReplayBar* bar = w.replayBar();
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentFrame() == 0; }, 5000));
  bar->seek(30);
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentFrame() == 30 && !bar->seeking(); }, 10000));
  bar->seek(10);
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentFrame() == 10 && !bar->seeking(); }, 10000));
  for (int i = 0; i < 5; ++i) {
    bar->stepForward();
    ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentFrame() == 11 + i; }, 5000));
  }
  w.plotsPanel()->flush();
  auto* chart = w.plotsPanel()->chart(visgrasp::plot::ChartKind::Error);
  chart->replot();
  const std::vector<double> t = drawnTimes(chart, kErrorChannel);
  ASSERT_FALSE(t.empty());
  for (size_t i = 1; i < t.size(); ++i) ASSERT_GT(t[i], t[i - 1]) << "a retrace at point " << i;
  EXPECT_NEAR(t.back(), 15 / 30.0, 1e-6);  // frame 15 is the last drawn
  EXPECT_LE(t.size(), 16u);
}

// ---- state that is stale or invisible ----

TEST_F(Workflow, SpaceTogglesPauseAndResumeAndPausedIsVisible) {
  WindowOptions o = demoOptions(true);
  o.pace = visgrasp::Pace::RealTime;
  MainWindow w(o);
  w.show();
  w.activateWindow();
  ASSERT_TRUE(waitOpened(w));
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.shownSnapshot() && w.host().running(); }, 5000));
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.statusPanel()->tickRate() > 10; }, 5000));
  QAction* pause = actionNamed(w, "Pause");
  ASSERT_NE(pause, nullptr);
  pause->trigger();  // Space's action
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.host().running(); }, 5000));
  w.host().sync();
  EXPECT_TRUE(pause->isChecked());
  EXPECT_EQ(pause->text(), "Resume");
  EXPECT_TRUE(w.statusPanel()->behaviorText().contains("paused"));
  // The rates fall to zero rather than freezing at their last value.
  EXPECT_GT(w.statusPanel()->tickRate(), 0.0);
  EXPECT_TRUE(QTest::qWaitFor([&] { return w.statusPanel()->tickRate() == 0.0; }, 5000))
      << w.statusPanel()->tickRate();
  EXPECT_TRUE(QTest::qWaitFor([&] { return w.statusPanel()->rateText().contains("0.0 Hz"); }, 2000))
      << w.statusPanel()->rateText().toStdString();
  const long paused_at = w.engine()->latest()->tick;
  // Space again resumes.
  pause->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().running(); }, 5000));
  EXPECT_FALSE(pause->isChecked());
  EXPECT_TRUE(QTest::qWaitFor([&] { return w.engine()->latest()->tick > paused_at + 3; }, 5000));
  EXPECT_FALSE(w.statusPanel()->behaviorText().contains("paused"));
}

TEST_F(Workflow, StopEndsTheRunAndStartRunsItAgainFromTheBeginningWithFreshPlots) {
  // At real-time pace the new run ticks at the frame rate, so the window takes (nearly) every
  // snapshot; the old run is stepped 60 ticks (2 s of run time) first.
  WindowOptions o = demoOptions();
  o.pace = visgrasp::Pace::RealTime;
  MainWindow w(o);
  w.show();
  ASSERT_TRUE(waitOpened(w));
  ASSERT_TRUE(ticksShown(w, 60));
  w.plotsPanel()->flush();
  w.plotsPanel()->chart(visgrasp::plot::ChartKind::Error)->replot();
  const std::vector<double> old_run =
      drawnTimes(w.plotsPanel()->chart(visgrasp::plot::ChartKind::Error), kErrorChannel);
  ASSERT_FALSE(old_run.empty());
  ASSERT_GE(old_run.back(), 59 / 30.0 - 1e-6);
  actionNamed(w, "Stop")->trigger();
  EXPECT_TRUE(w.runEnded());
  EXPECT_TRUE(w.statusPanel()->behaviorText().contains("ended"));
  actionNamed(w, "Start")->trigger();
  ASSERT_TRUE(waitOpened(w));
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().running() && w.shownSnapshot(); }, 5000));
  w.host().pause();
  w.host().sync();
  EXPECT_FALSE(w.runEnded());
  w.plotsPanel()->flush();
  auto* chart = w.plotsPanel()->chart(visgrasp::plot::ChartKind::Error);
  chart->replot();
  const std::vector<double> t = drawnTimes(chart, kErrorChannel);
  ASSERT_FALSE(t.empty());
  // The window takes the newest snapshot, so a loaded machine may let a few ticks go by
  // unplotted; a run that went on from the old one's clock would start at 2 s or later.
  EXPECT_LT(t.front(), 0.5 * old_run.back()) << "the new run did not start from the beginning";
  for (size_t i = 1; i < t.size(); ++i)
    ASSERT_GT(t[i], t[i - 1]) << "the old run is still plotted, at " << i << " of " << t.size();
  // Ctrl+R restarts too.
  QAction* restart = actionNamed(w, "Restart");
  ASSERT_NE(restart, nullptr);
  EXPECT_EQ(restart->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_R));
}

TEST_F(Workflow, TheChartsKeepTheWholeRunSoAnyWindowCanBeShown) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  w.plotsPanel()->setTimeWindow(5);
  ASSERT_TRUE(ticksShown(w, 300));  // 10 s of run time
  w.plotsPanel()->flush();
  auto* chart = w.plotsPanel()->chart(visgrasp::plot::ChartKind::Error);
  chart->replot();
  const std::vector<double> last5 = drawnTimes(chart, kErrorChannel);
  ASSERT_FALSE(last5.empty());
  EXPECT_GT(last5.front(), 4.9);  // the 5 s window
  EXPECT_LE(last5.back(), 299 / 30.0 + 1e-6);
  w.plotsPanel()->setTimeWindow(0);  // the whole run
  chart->replot();
  const std::vector<double> t = drawnTimes(chart, kErrorChannel);
  ASSERT_FALSE(t.empty());
  EXPECT_LT(t.front(), 0.1) << "the data before the window were lost";
  // (The same newest point: a tick without features has no error point, so the last one need
  // not be the last tick's.)
  EXPECT_DOUBLE_EQ(t.back(), last5.back());
  EXPECT_GT(t.size(), last5.size());
}

TEST_F(Workflow, AFailedSourceShowsThatNothingIsOpen) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  ASSERT_NE(shownTick(w), nullptr);
  ASSERT_FALSE(w.videoView()->frame().isNull());
  w.openSource("sim:" + tmp_.filePath("no-such-scenario.yaml"), "sim", true);
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.messageLine()->isVisible(); }, 5000));
  EXPECT_TRUE(QTest::qWaitFor(
      [&] { return w.statusPanel()->behaviorText().contains("nothing open"); }, 5000));
  EXPECT_TRUE(w.videoView()->frame().isNull()) << "the old run's last frame is still shown";
  EXPECT_EQ(w.shownSnapshot(), nullptr);
  EXPECT_FALSE(w.statusPanel()->rateText().contains("Hz"));
}

TEST_F(Workflow, AnErrorLineGoesAfterALaterSuccess) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  const QString good = tmp_.filePath("good.yaml");
  QString error;
  ASSERT_TRUE(w.saveProfile(good, &error)) << error.toStdString();
  w.openSource("sim:" + tmp_.filePath("missing.yaml"), "sim", false);
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.messageLine()->isVisible(); }, 5000));
  ASSERT_TRUE(w.loadProfile(good, &error)) << error.toStdString();
  EXPECT_FALSE(w.messageLine()->isVisible()) << "the old error is still shown";
}

// ---- input the window refuses ----

TEST_F(Workflow, AProfileIsOrdinaryYamlAndEveryErrorIsListedWithItsLine) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  auto write = [&](const QString& name, const char* text) {
    QFile f(tmp_.filePath(name));
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return f.fileName();
  };
  QString error;
  // No "%YAML:1.0" line: accepted.
  const QString plain = write("plain.yaml", "# my gains\nfar:\n  k_v: 0.7\nnear:\n  k_w: 0.9\n");
  ASSERT_TRUE(w.loadProfile(plain, &error)) << error.toStdString();
  EXPECT_DOUBLE_EQ(w.tuningPanel()->params().get("far.k_v"), 0.7);
  EXPECT_DOUBLE_EQ(w.tuningPanel()->params().get("near.k_w"), 0.9);
  // Malformed: file:line: what.
  const QString broken = write("broken.yaml", "far:\n  k_v: 0.3\n  k_w 0.2\n");
  ASSERT_FALSE(w.loadProfile(broken, &error));
  EXPECT_TRUE(error.startsWith(broken + ":3: ")) << error.toStdString();
  EXPECT_FALSE(error.contains("OpenCV")) << error.toStdString();
  // Two wrong values: both listed, each with its line.
  const QString wrong = write("wrong.yaml", "far:\n  k_v: 99\n  k_nonsense: 1\n");
  ASSERT_FALSE(w.loadProfile(wrong, &error));
  EXPECT_TRUE(error.contains(wrong + ":2: ")) << error.toStdString();
  EXPECT_TRUE(error.contains(wrong + ":3: unknown key 'far.k_nonsense'")) << error.toStdString();
}

TEST_F(Workflow, DefaultsAsksFirstAndTheLogSaysWhatChanged) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  const double def = visgrasp::findParam("far.k_v")->def;
  ASSERT_TRUE(w.tuningPanel()->setValue("far.k_v", 0.8));
  auto* defaults = w.tuningPanel()->findChild<QPushButton*>("tuning_defaults");
  ASSERT_NE(defaults, nullptr);
  defaults->click();
  auto* ask = shownDialog<QMessageBox>(w);
  ASSERT_NE(ask, nullptr) << "Defaults reset without asking";
  EXPECT_DOUBLE_EQ(w.tuningPanel()->params().get("far.k_v"), 0.8) << "reset before the answer";
  EXPECT_TRUE(ask->informativeText().contains("far.k_v 0.8 → 0.5")) << ask->informativeText().toStdString();
  ask->button(QMessageBox::Yes)->click();
  EXPECT_DOUBLE_EQ(w.tuningPanel()->params().get("far.k_v"), def);
  EXPECT_DOUBLE_EQ(tick(w) ? w.engine()->params().get("far.k_v") : -1, def);
  EXPECT_TRUE(w.eventLog()->toPlainText().contains("defaults: far.k_v 0.8 → 0.5"))
      << w.eventLog()->toPlainText().toStdString();
}

#endif  // VISGRASP_HAVE_APP

#ifdef VISGRASP_HAVE_APP
#include <QTableWidget>

#include "app/run_list.h"

// ---- comparing runs ----

TEST_F(Workflow, TheRunListComparesRunsAndReRunsARecordingWithTheCurrentGains) {
  WindowOptions o = demoOptions(true);
  MainWindow w(o);
  w.show();
  ASSERT_TRUE(waitOpened(w));
  w.setRecordingParent(tmp_.path());
  auto* runs = w.runList();
  // The demo, to its grasp (fast pace); then a gain changed and the run again.
  ASSERT_TRUE(QTest::qWaitFor([&] { return runs->runs().size() == 1; }, 60000));
  EXPECT_EQ(runs->runs()[0].outcome, "grasped");
  EXPECT_GT(runs->runs()[0].grasp_time, 1.0);
  EXPECT_TRUE(std::isfinite(runs->runs()[0].final_error));
  ASSERT_TRUE(w.tuningPanel()->setValue("far.k_v", 0.9));
  actionNamed(w, "● Record")->trigger();  // armed: the run ended
  actionNamed(w, "Restart")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return runs->runs().size() == 2; }, 60000));
  const auto& second = runs->runs()[1];
  EXPECT_TRUE(second.gains.contains("far.k_v 0.5 → 0.9")) << second.gains.toStdString();
  EXPECT_EQ(runs->table()->rowCount(), 2);
  EXPECT_FALSE(second.recording.isEmpty());
  EXPECT_NE(second.grasp_time, runs->runs()[0].grasp_time) << "the gain changed nothing";
  QString error;
  const QString csv = tmp_.filePath("runs.csv");
  ASSERT_TRUE(runs->exportCsv(csv, &error)) << error.toStdString();
  QFile f(csv);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
  ASSERT_EQ(lines.size(), 3);
  EXPECT_TRUE(lines[0].startsWith("run,source,recording,gains_changed,outcome,time_to_grasp_s"));
  EXPECT_TRUE(lines[2].contains("grasped"));
  // Re-run the second run's recording with the gains as they are now.
  actionNamed(w, "Stop")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.host().recording(); }, 5000));
  runs->table()->selectRow(1);
  QPushButton* rerun = nullptr;
  for (auto* b : runs->findChildren<QPushButton*>())
    if (b->text().startsWith("Re-run")) rerun = b;
  ASSERT_NE(rerun, nullptr);
  ASSERT_TRUE(rerun->isEnabled());
  rerun->click();
  ASSERT_TRUE(waitOpened(w));
  EXPECT_EQ(w.host().source(), "run:" + second.recording);
  EXPECT_TRUE(QTest::qWaitFor([&] { return w.replayBar()->currentFrame() > 5; }, 10000));
  EXPECT_DOUBLE_EQ(w.engine()->params().get("far.k_v"), 0.9);
}
#endif  // VISGRASP_HAVE_APP

#ifdef VISGRASP_HAVE_APP
#include <QDockWidget>

// Two runs made in the window with different gains, both selected in the Runs tab: the time
// plots draw both runs' curves (time from each run's start, a colour per run), equal to what
// each run's recording holds; "Back to live" shows the live run again.
TEST_F(Workflow, TwoSelectedRunsOverlayTheirCurvesEqualToEachRunsTelemetry) {
  using visgrasp::plot::ChartKind;
  MainWindow w(demoOptions());
  w.resize(1600, 1000);
  w.show();
  ASSERT_TRUE(waitOpened(w));
  const QString dirs[] = {tmp_.filePath("run1"), tmp_.filePath("run2")};
  for (int run = 0; run < 2; ++run) {
    if (run == 1) {
      ASSERT_TRUE(w.tuningPanel()->setValue("far.k_v", 0.9));
      w.openSource("sim:" + visgrasp::app::demoScenario(), "sim", false);
      ASSERT_TRUE(waitOpened(w));
    }
    w.startRecording(dirs[run]);
    ASSERT_TRUE(ticksShown(w, 45));
    actionNamed(w, "Stop")->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return !w.host().recording(); }, 5000));
  }
  auto* runs = w.runList();
  ASSERT_EQ(runs->runs().size(), 2u);
  EXPECT_TRUE(runs->runs()[1].gains.contains("far.k_v 0.5 → 0.9"));

  // Both rows selected with the mouse (Ctrl+click the second) in the Runs tab.
  for (auto* d : w.findChildren<QDockWidget*>())
    if (d->objectName() == "dock_runs") d->raise();
  QTableWidget* table = runs->table();
  ASSERT_TRUE(QTest::qWaitFor([&] { return table->isVisible(); }, 2000));
  const QRect r0 = table->visualItemRect(table->item(0, 1));
  const QRect r1 = table->visualItemRect(table->item(1, 1));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, r0.center());
  EXPECT_FALSE(w.plotsPanel()->comparing()) << "one run is no comparison";
  QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::ControlModifier, r1.center());
  ASSERT_TRUE(w.plotsPanel()->comparing());
  EXPECT_TRUE(w.plotsPanel()->liveButton()->isVisible());

  struct Curve {
    ChartKind kind;
    QString channel;
    std::function<double(const visgrasp::TickRecord&)> value;
  };
  const double deg = 180.0 / M_PI;
  const Curve curves[] = {
      {ChartKind::Error, kErrorChannel, [](auto& r) { return r.error_norm1; }},
      {ChartKind::Joints, "θ1", [deg](auto& r) { return r.arm.theta1 * deg; }},
      {ChartKind::Joints, "tilt", [deg](auto& r) { return r.arm.tilt() * deg; }},
      {ChartKind::Velocities, "v_B", [](auto& r) { return r.u[0]; }},
      {ChartKind::Velocities, "dθ2", [](auto& r) { return r.u[3]; }},
  };
  std::vector<double> v_b[2];
  for (int run = 0; run < 2; ++run) {
    visgrasp::runtime::RunSource source(dirs[run]);
    QString error;
    ASSERT_TRUE(source.open(&error)) << error.toStdString();
    const auto& ticks = source.recordedTicks();
    ASSERT_EQ(ticks.size(), 45u);
    const double t0 = ticks.front().time;
    for (const Curve& c : curves) {
      auto* chart = w.plotsPanel()->chart(c.kind);
      const QString name = QStringLiteral("run %1 %2").arg(run + 1).arg(c.channel);
      QXYSeries* series = chart->seriesOf(name);
      ASSERT_NE(series, nullptr) << name.toStdString();
      EXPECT_TRUE(series->isVisible());
      EXPECT_EQ(series->pen().color(), visgrasp::app::RunList::colour(size_t(run)));
      std::vector<QPointF> expected;
      for (const auto& r : ticks) {
        const double v = c.value(r);
        if (std::isfinite(v) && (c.kind != ChartKind::Error || v > 0))
          expected.emplace_back(r.time - t0, v);
      }
      const QList<QPointF> drawn = series->points();
      ASSERT_FALSE(expected.empty());
      ASSERT_EQ(size_t(drawn.size()), expected.size()) << name.toStdString();
      for (size_t i = 0; i < expected.size(); ++i) {
        EXPECT_NEAR(drawn[qsizetype(i)].x(), expected[i].x(), 1e-9) << name.toStdString() << i;
        EXPECT_NEAR(drawn[qsizetype(i)].y(), expected[i].y(), 1e-9) << name.toStdString() << i;
      }
      if (c.channel == "v_B")
        for (const QPointF& p : expected) v_b[run].push_back(p.y());
    }
  }
  EXPECT_NE(v_b[0], v_b[1]) << "the two runs' commands are the same: the gain changed nothing";
  // The live run's curves are hidden meanwhile, and the legend names both runs.
  auto* error_chart = w.plotsPanel()->chart(ChartKind::Error);
  EXPECT_FALSE(error_chart->seriesOf(kErrorChannel)->isVisible());
  auto* legend = w.plotsPanel()->findChild<QLabel*>("legend_error");
  ASSERT_NE(legend, nullptr);
  EXPECT_TRUE(legend->text().contains("run&nbsp;1") && legend->text().contains("run&nbsp;2"))
      << legend->text().toStdString();

  // Back to live with a click.
  QTest::mouseClick(w.plotsPanel()->liveButton(), Qt::LeftButton);
  EXPECT_FALSE(w.plotsPanel()->comparing());
  EXPECT_TRUE(table->selectionModel()->selectedRows().isEmpty());
  EXPECT_EQ(error_chart->seriesOf("run 1 " + kErrorChannel), nullptr);
  EXPECT_TRUE(error_chart->seriesOf(kErrorChannel)->isVisible());
}
#endif  // VISGRASP_HAVE_APP
