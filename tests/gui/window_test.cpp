// The operator window (issue 7) against the real engine, offscreen: it builds, gains and desired
// features reach the engine at the next tick, the e-stop zeroes the command at once, picking on
// the letterboxed video gives image pixels, the serial panel streams with a robot on a pty, and
// the replay slider seeks. Compiles to nothing in a test binary that does not link visgrasp::app.
#ifdef VISGRASP_HAVE_APP
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QTemporaryDir>
#include <QLabel>
#include <QSignalSpy>
#include <QTest>
#include <cmath>

#include "app/desired_panel.h"
#include "app/main_window.h"
#include "app/replay_bar.h"
#include "app/serial_panel.h"
#include "app/status_panel.h"
#include "app/source_dialog.h"
#include "app/tuning_panel.h"
#include "plot/video_view.h"
#include "robot/pty_fixture.h"
#include "robot/robot_endpoint.h"
#include "window_helpers.h"

using visgrasp::app::MainWindow;
using visgrasp::app::WindowOptions;

namespace {

using visgrasp::testing::demoOptions;
using visgrasp::testing::tick;
using visgrasp::testing::waitOpened;

}  // namespace

TEST(Window, BuildsWithEveryPanel) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  EXPECT_NE(w.videoView(), nullptr);
  EXPECT_NE(w.plotsPanel(), nullptr);
  // The tuning editors come from the parameter table: every far./near. parameter has one.
  for (const auto& d : visgrasp::paramTable()) {
    if (d.name.rfind("far.", 0) == 0 || d.name.rfind("near.", 0) == 0) {
      EXPECT_NE(w.tuningPanel()->editorOf(d.name), nullptr) << d.name;
    }
  }
  // Gains are shown in the table's display unit with the table's range.
  auto* kv = qobject_cast<QDoubleSpinBox*>(w.tuningPanel()->editorOf("far.k_v"));
  ASSERT_NE(kv, nullptr);
  EXPECT_DOUBLE_EQ(kv->maximum(), visgrasp::findParam("far.k_v")->max);
  EXPECT_TRUE(w.estopButton()->isVisible());
  // The first tick fills the view with a frame of the camera's size.
  const auto s = tick(w);
  ASSERT_NE(s, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.shownSnapshot() != nullptr; }, 5000));
  w.redraw();
  EXPECT_EQ(w.videoView()->frame().width(), s->frame.cols);
  EXPECT_EQ(w.videoView()->frame().height(), s->frame.rows);
}

TEST(Window, GainTypedInTheTuningPanelReachesTheEngineAtTheNextTick) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  tick(w);
  ASSERT_DOUBLE_EQ(w.engine()->params().get("far.k_w"), visgrasp::findParam("far.k_w")->def);
  auto* box = qobject_cast<QDoubleSpinBox*>(w.tuningPanel()->editorOf("far.k_w"));
  ASSERT_NE(box, nullptr);
  QLineEdit* edit = box->findChild<QLineEdit*>();
  ASSERT_NE(edit, nullptr);
  box->setFocus();
  edit->selectAll();
  QTest::keyClicks(edit, "1.25");
  EXPECT_DOUBLE_EQ(w.engine()->params().get("far.k_w"), 0.5) << "applied before Enter";
  QTest::keyClick(edit, Qt::Key_Return);
  EXPECT_TRUE(w.tuningPanel()->isMarkedModified("far.k_w"));
  tick(w);
  EXPECT_DOUBLE_EQ(w.engine()->params().get("far.k_w"), 1.25);
  EXPECT_DOUBLE_EQ(w.engine()->params().get("far.k_v"), 0.5);  // nothing else changed
  // Undo to start returns the engine to the values the run started with.
  w.tuningPanel()->undoToBaseline();
  tick(w);
  EXPECT_DOUBLE_EQ(w.engine()->params().get("far.k_w"), 0.5);
  EXPECT_FALSE(w.tuningPanel()->isMarkedModified("far.k_w"));
}

TEST(Window, EscapeIsAnEmergencyStopThatZeroesTheCommandAtOnce) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  // Tick until the demo's approach commands motion.
  visgrasp::SnapshotPtr s;
  for (int i = 0; i < 120; ++i) {
    s = tick(w);
    if (s && s->record.u.cwiseAbs().maxCoeff() > 1e-4) break;
  }
  ASSERT_TRUE(s && s->record.u.cwiseAbs().maxCoeff() > 1e-4) << "the demo never moved";
  // Esc is application-wide: it works with the focus in a tuning editor.
  w.tuningPanel()->editorOf("far.k_v")->setFocus();
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Escape);
  EXPECT_TRUE(w.engine()->emergencyStopped());
  s = tick(w);
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(s->estop);
  EXPECT_EQ(s->record.u, visgrasp::Command::Zero());
  s = tick(w);
  EXPECT_EQ(s->record.u, visgrasp::Command::Zero()) << "the e-stop is latched";
  w.clearEmergencyStop();
  EXPECT_FALSE(w.engine()->emergencyStopped());
}

TEST(Window, ClickAndDragOnTheLetterboxedViewSetDesiredFeaturesInImagePixels) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  tick(w);
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.shownSnapshot() != nullptr; }, 5000));
  w.redraw();
  visgrasp::plot::VideoView* view = w.videoView();
  // A wide view: the 640x480 frame is letterboxed left and right.
  view->setMinimumSize(0, 0);
  view->setFixedSize(800, 400);
  QTest::qWait(0);
  ASSERT_EQ(view->size(), QSize(800, 400));
  const double scale = std::min(800.0 / 640, 400.0 / 480);  // 0.8333
  const double x0 = (800 - 640 * scale) / 2, y0 = (400 - 480 * scale) / 2;
  // Image pixel (u, v) covers [u - 0.5, u + 0.5): its centre is at x0 + (u + 0.5) * scale.
  auto at = [&](double u, double v) {
    return QPoint(int(std::lround(x0 + (u + 0.5) * scale)),
                  int(std::lround(y0 + (v + 0.5) * scale)));
  };
  const double tol = 0.5 / scale + 0.01;  // a widget pixel's worth of image pixels

  // Far: two clicks, top-left then bottom-right.
  auto* pick_far = w.desiredPanel()->findChildren<QPushButton*>().value(0);
  ASSERT_NE(pick_far, nullptr);
  ASSERT_TRUE(pick_far->isCheckable());
  pick_far->click();
  ASSERT_EQ(view->picking(), visgrasp::plot::VideoView::FeatureSet::Far);
  QTest::mouseClick(view, Qt::LeftButton, {}, at(200, 120));
  QTest::mouseClick(view, Qt::LeftButton, {}, at(330, 300));
  const auto far = w.desiredPanel()->desired().far;
  EXPECT_NEAR(far[0], 200, tol);
  EXPECT_NEAR(far[1], 120, tol);
  EXPECT_NEAR(far[2], 330, tol);
  EXPECT_NEAR(far[3], 300, tol);
  // A click in the letterbox bar is ignored.
  EXPECT_FALSE(view->widgetToImage(QPointF(x0 / 2, 200)).has_value());

  // Near: a dragged rectangle.
  view->beginPick(visgrasp::plot::VideoView::FeatureSet::Near);
  QTest::mousePress(view, Qt::LeftButton, {}, at(250, 200));
  QMouseEvent move(QEvent::MouseMove, QPointF(at(280, 230)),
                   view->mapToGlobal(QPointF(at(280, 230))), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QApplication::sendEvent(view, &move);
  QMouseEvent move2(QEvent::MouseMove, QPointF(at(300, 260)),
                    view->mapToGlobal(QPointF(at(300, 260))), Qt::NoButton, Qt::LeftButton,
                    Qt::NoModifier);
  QApplication::sendEvent(view, &move2);
  QTest::mouseRelease(view, Qt::LeftButton, {}, at(300, 260));
  const auto near = w.desiredPanel()->desired().near;
  EXPECT_NEAR(near[0], 250, tol);
  EXPECT_NEAR(near[1], 200, tol);
  EXPECT_NEAR(near[2], 300, tol);
  EXPECT_NEAR(near[3], 260, tol);

  // Both reach the engine at the next tick, with the camera tilt of the snapshot they were
  // picked on.
  const double tilt = w.shownSnapshot()->record.arm.tilt();
  const auto s = tick(w);
  EXPECT_TRUE(s->desired.far.isApprox(far));
  EXPECT_TRUE(s->desired.near.isApprox(near));
  EXPECT_DOUBLE_EQ(w.desiredPanel()->desired().far_tilt, tilt);
}

// The serial panel has no link of its own: Connect opens the run's robot on the port (the
// engine's link, one session on the robot's side), the panel shows that link's state, Hello and
// traffic, an Esc reaches the robot over it as a Stop, and Disconnect lets it go.
TEST(Window, TheSerialPanelDrivesTheRunsOneRobotLinkOnAPty) {
  visgrasp::test::Pty pty;
  ASSERT_FALSE(pty.slavePath().empty());
  visgrasp::robot::EndpointSettings robot_settings;
  robot_settings.firmware = "pty-robot";
  visgrasp::robot::RobotEndpoint robot(robot_settings);
  ASSERT_TRUE(robot.attachFd(pty.master(), false));
  QSignalSpy sessions(&robot, &visgrasp::robot::RobotEndpoint::sessionOpened);
  QSignalSpy stops(&robot, &visgrasp::robot::RobotEndpoint::motorsStopped);
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(waitOpened(w));
  auto* panel = w.serialPanel();
  const QString port = QString::fromStdString(pty.slavePath());
  panel->setPort(port);
  EXPECT_EQ(panel->port(), port);
  QPushButton* connect = nullptr;
  for (auto* b : panel->findChildren<QPushButton*>())
    if (b->text() == "Connect") connect = b;
  ASSERT_NE(connect, nullptr);
  connect->click();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen(); }, 10000));
  EXPECT_EQ(w.host().robot(), "serial:" + port) << "the panel's port is not the run's robot";
  using visgrasp::robot::LinkState;
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->state() == LinkState::Streaming; }, 10000))
      << panel->stateText().toStdString();
  EXPECT_TRUE(robot.sessionOpen());
  EXPECT_EQ(sessions.count(), 1) << "more than one connection to the robot";
  EXPECT_EQ(connect->text(), "Disconnect");
  const QString streaming = visgrasp::robot::SerialLink::stateName(LinkState::Streaming);
  EXPECT_TRUE(w.statusPanel()->linkText().contains(streaming));
  // The engine's link, decoded (Hello, HelloAck, States...), and the robot's Hello.
  EXPECT_TRUE(QTest::qWaitFor([&] { return panel->trafficLines() > 3; }, 5000));
  bool hello = false;
  for (auto* l : panel->findChildren<QLabel*>()) hello |= l->text().contains("pty-robot");
  EXPECT_TRUE(hello);
  EXPECT_FALSE(w.host().running()) << "connecting started the run";
  // The e-stop goes to the robot over that one link.
  QTest::keyClick(&w, Qt::Key_Escape);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        for (const auto& args : stops)
          if (args[0].value<visgrasp::robot::StopReason>() ==
              visgrasp::robot::StopReason::StopCommand)
            return true;
        return false;
      },
      5000))
      << "the robot got no Stop";
  connect->click();  // Disconnect
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen() && w.host().robot() == "sim"; },
                              10000));
  EXPECT_EQ(panel->state(), LinkState::Closed);
  EXPECT_EQ(connect->text(), "Connect");
  EXPECT_EQ(sessions.count(), 1);
}

TEST(Window, ReplaySliderSeeksToTheChosenFrame) {
  QTemporaryDir tmp;
  const QString run = tmp.filePath("run");
  {
    // A short simulated run recorded by the engine itself (in this thread).
    visgrasp::Engine e;
    ASSERT_TRUE(e.open("sim:" + visgrasp::app::demoScenario(), "sim", visgrasp::Pace::Fast));
    ASSERT_TRUE(e.startRecording(run));
    for (int i = 0; i < 40; ++i) ASSERT_TRUE(e.tickOnce());
    e.stopRecording();
    e.close();
  }
  WindowOptions o = demoOptions();
  o.source = "run:" + run;
  MainWindow w(o);
  w.show();
  ASSERT_TRUE(waitOpened(w));
  visgrasp::app::ReplayBar* bar = w.replayBar();
  ASSERT_TRUE(bar->loaded());
  EXPECT_EQ(bar->frames(), 40);
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentFrame() == 0; }, 5000));
  bar->slider()->setValue(25);
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentFrame() == 25; }, 10000));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return w.shownSnapshot() && w.shownSnapshot()->record.frame == 25; }, 5000));
  // Then a step forward shows the next frame, and back the one before.
  bar->stepForward();
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentFrame() == 26; }, 5000));
  EXPECT_EQ(w.shownSnapshot()->record.frame, 26);
  bar->stepBack();
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentFrame() == 25; }, 10000));
  EXPECT_EQ(w.engine()->latest()->record.frame, 25);
  EXPECT_EQ(bar->slider()->value(), 25);
}

#endif  // VISGRASP_HAVE_APP
