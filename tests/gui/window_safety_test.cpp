// The window's part of the safety issue (#14), offscreen against the real engine: Esc stops from
// every dialog, menu and popup; the EMERGENCY STOP button is visible and clickable at 1024x700
// and 1920x1080, with a dialog open too. Compiles to nothing without visgrasp::app.
#ifdef VISGRASP_HAVE_APP
#include <gtest/gtest.h>

#include <QAbstractItemView>
#include <QComboBox>
#include <QFileDialog>
#include <QGuiApplication>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>

#include <QPlainTextEdit>
#include <QStatusBar>

#include "app/calibration_dialog.h"
#include "app/desired_panel.h"
#include "app/main_window.h"
#include "app/plots_panel.h"
#include "app/serial_panel.h"
#include "app/source_dialog.h"
#include "app/status_panel.h"
#include "app/tuning_panel.h"
#include "robot/pty_fixture.h"
#include "robot/robot_endpoint.h"
#include "window_helpers.h"

using visgrasp::app::MainWindow;
using visgrasp::app::WindowOptions;

namespace {

using visgrasp::testing::demoOptions;
using visgrasp::testing::shownTick;
using visgrasp::testing::tick;
using visgrasp::testing::actionNamed;
using visgrasp::testing::shownDialog;

bool moves(const visgrasp::SnapshotPtr& s) {
  return s && s->record.u.cwiseAbs().maxCoeff() > 1e-4;
}

// Releases an e-stop and the hold it leaves (the operator's Start; the ticks stay the test's),
// then ticks until the demo commands motion.
void moving(MainWindow& w) {
  if (w.engine()->emergencyStopped()) w.clearEmergencyStop();
  w.host().start();
  w.host().pause();
  visgrasp::SnapshotPtr s;
  for (int i = 0; i < 120 && !moves(s); ++i) s = tick(w);
  ASSERT_TRUE(moves(s)) << "the demo does not move";
  ASSERT_FALSE(w.engine()->emergencyStopped());
}

// Esc sent to `target` (the widget with the keyboard) latches the e-stop and the next tick
// commands zero.
void expectEscStops(MainWindow& w, QWidget* target, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_NE(target, nullptr);
  QWidget* focus = target->focusWidget() ? target->focusWidget() : target;
  QTest::keyClick(focus, Qt::Key_Escape);
  EXPECT_TRUE(w.engine()->emergencyStopped());
  const auto s = tick(w);
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(s->estop);
  EXPECT_EQ(s->record.u, visgrasp::Command::Zero());
}

using WindowSafety = visgrasp::testing::WindowTest;

}  // namespace

TEST_F(WindowSafety, EscapeStopsFromEveryDialogMenuAndPopup) {
  WindowOptions o = demoOptions();
  o.persist = true;  // as an interactive start (the settings in a temporary folder)
  MainWindow w(o);
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen(); }, 10000));

  // The source and robot dialog, and the Qt file dialog of one of its Browse buttons.
  moving(w);
  actionNamed(w, "Source and robot…")->trigger();
  auto* source = shownDialog<visgrasp::app::SourceDialog>(w);
  expectEscStops(w, source, "source and robot dialog");
  moving(w);
  actionNamed(w, "Source and robot…")->trigger();
  source = shownDialog<visgrasp::app::SourceDialog>(w);
  ASSERT_NE(source, nullptr);
  for (QPushButton* b : source->findChildren<QPushButton*>())
    if (b->text() == "Browse…" && b->isVisible()) {
      b->click();
      break;
    }
  auto* browse = shownDialog<QFileDialog>(w);
  ASSERT_NE(browse, nullptr);
  EXPECT_TRUE(browse->testOption(QFileDialog::DontUseNativeDialog));
  expectEscStops(w, browse, "source dialog's file dialog");
  source->close();

  // The file dialogs of Load profile, Record and Export.
  for (const char* name : {"Load tuning profile…", "Recording folder…", "Export all plots…"}) {
    moving(w);
    QAction* a = actionNamed(w, name);
    ASSERT_NE(a, nullptr) << name;
    a->trigger();
    QFileDialog* d = shownDialog<QFileDialog>(w);
    ASSERT_NE(d, nullptr) << name;
    EXPECT_TRUE(d->testOption(QFileDialog::DontUseNativeDialog)) << name;
    expectEscStops(w, d, name);
    QTRY_VERIFY_WITH_TIMEOUT(!d->isVisible(), 2000);  // Esc closes the dialog too
  }
  EXPECT_FALSE(actionNamed(w, "● Record")->isChecked()) << "choosing a folder records nothing";

  // A message box and the calibration dialog.
  moving(w);
  actionNamed(w, "Keyboard shortcuts")->trigger();
  expectEscStops(w, shownDialog<QMessageBox>(w), "message box");
  moving(w);
  actionNamed(w, "Camera calibration…")->trigger();
  expectEscStops(w, shownDialog<visgrasp::app::CalibrationDialog>(w), "calibration dialog");

  // A menu of the menu bar, and a combo box's popup.
  moving(w);
  QMenu* run = nullptr;
  for (QAction* a : w.menuBar()->actions())
    if (a->menu() && a->text().remove('&') == "Run") run = a->menu();
  ASSERT_NE(run, nullptr);
  run->popup(w.mapToGlobal(QPoint(40, 40)));
  ASSERT_TRUE(QTest::qWaitFor([&] { return run->isVisible(); }, 2000));
  expectEscStops(w, run, "menu");
  run->close();
  moving(w);
  auto* combo = w.tuningPanel()->findChild<QComboBox*>();
  ASSERT_NE(combo, nullptr);
  combo->showPopup();
  ASSERT_TRUE(QTest::qWaitFor([&] { return combo->view()->isVisible(); }, 2000));
  expectEscStops(w, combo->view(), "combo box popup");
  combo->hidePopup();
}

TEST_F(WindowSafety, TheStopButtonIsClickableWhileADialogIsOpen) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen(); }, 10000));
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  moving(w);
  actionNamed(w, "Source and robot…")->trigger();
  ASSERT_NE(shownDialog<visgrasp::app::SourceDialog>(w), nullptr);
  // Nothing blocks the main window...
  EXPECT_EQ(QGuiApplication::modalWindow(), nullptr);
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
  // ... so a click on the button, through the window system (where modality blocks), stops.
  QPushButton* b = w.estopButton();
  QTest::mouseClick(w.windowHandle(), Qt::LeftButton, {}, b->mapTo(&w, b->rect().center()));
  EXPECT_TRUE(w.engine()->emergencyStopped());
  EXPECT_EQ(tick(w)->record.u, visgrasp::Command::Zero());
}

TEST_F(WindowSafety, TheStopButtonIsOnScreenAt1024x700And1920x1080) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const QSize min = w.minimumSizeHint();
  EXPECT_LE(min.width(), 1024);
  EXPECT_LE(min.height(), 700);
  for (const QSize size : {QSize(1024, 700), QSize(1920, 1080)}) {
    SCOPED_TRACE(QStringLiteral("%1x%2").arg(size.width()).arg(size.height()).toStdString());
    w.resize(size);
    QTRY_COMPARE_WITH_TIMEOUT(w.size(), size, 2000);  // a larger minimum size would refuse it
    QCoreApplication::processEvents();                // the toolbars' layouts
    QPushButton* b = w.estopButton();
    EXPECT_TRUE(b->isVisible());
    EXPECT_EQ(b->window(), &w) << "in a popup (the toolbar's overflow menu)";
    EXPECT_EQ(b->parentWidget(), w.estopBar());
    EXPECT_FALSE(b->visibleRegion().isEmpty());
    const QRect r(b->mapTo(&w, QPoint(0, 0)), b->size());
    EXPECT_TRUE(w.rect().contains(r));
    EXPECT_GE(b->width(), b->minimumWidth());
    // The status bar (link, recording, E-STOP) is inside the window too.
    QStatusBar* bar = w.statusBar();
    EXPECT_TRUE(bar->isVisible());
    EXPECT_TRUE(w.rect().contains(QRect(bar->mapTo(&w, QPoint(0, 0)), bar->size())));
  }
  // The first size fits the screen's available area, frame included.
  EXPECT_EQ(visgrasp::app::initialWindowSize(QSize(1920, 1080)), QSize(1600, 1000));
  const QSize small = visgrasp::app::initialWindowSize(QSize(1280, 720));
  EXPECT_LE(small.width(), 1280 - 16);
  EXPECT_LE(small.height(), 720 - 48);
}

TEST_F(WindowSafety, AFailedOutcomeIsRedWithItsReasonAndAGraspGreen) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen(); }, 10000));
  // The engine's signals as a run ends: the reason's event, then the outcome.
  auto finish = [&](const QString& reason, const QString& outcome) {
    emit w.engine()->engineEvent(3.0, "grasp", reason);
    emit w.engine()->finished(outcome);
    return QTest::qWaitFor([&] { return w.messageLine()->text().contains(outcome); }, 5000);
  };
  // The message line's background: red for a failure, green for a success.
  auto background = [&] { return w.messageLine()->grab().toImage().pixelColor(1, 1); };

  for (const QString outcome : {"missed", "gripper_timeout", "target_lost", "stopped"}) {
    SCOPED_TRACE(outcome.toStdString());
    ASSERT_TRUE(finish("the reason of " + outcome, outcome));
    EXPECT_TRUE(w.messageLine()->isVisible());
    EXPECT_TRUE(w.messageLine()->text().contains("the reason of " + outcome));
    const QColor c = background();
    EXPECT_GT(c.red(), c.green() + 10) << c.name().toStdString();
    QLabel* status = w.statusPanel()->outcomeLabel();
    EXPECT_TRUE(status->isVisible());
    EXPECT_TRUE(status->text().contains(outcome));
    EXPECT_TRUE(status->text().contains("#d0342c")) << status->text().toStdString();
  }
  ASSERT_TRUE(finish("gripper closed on the target: grasped", "grasped"));
  const QColor c = background();
  EXPECT_GT(c.green(), c.red() + 10) << c.name().toStdString();
  EXPECT_TRUE(w.statusPanel()->outcomeLabel()->text().contains("#2e9d41"));
}

TEST_F(WindowSafety, AHoldShowsItsReasonInTheBannerWithStartUntilTheOperatorStarts) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen(); }, 10000));
  ASSERT_NE(shownTick(w), nullptr);
  EXPECT_FALSE(w.banner()->isVisible());
  const QString reason = "link restored: press Start to resume";
  w.engine()->hold(reason);
  const auto s = shownTick(w);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->record.u, visgrasp::Command::Zero());
  EXPECT_TRUE(w.banner()->isVisible());
  EXPECT_TRUE(w.bannerText()->text().contains(reason)) << w.bannerText()->text().toStdString();
  auto* start = w.banner()->findChild<QPushButton*>();
  ASSERT_NE(start, nullptr);
  ASSERT_TRUE(start->isVisible());
  QTest::mouseClick(start, Qt::LeftButton);
  w.host().sync();
  EXPECT_TRUE(w.engine()->heldReason().isEmpty());
  w.host().pause();
  ASSERT_NE(shownTick(w), nullptr);
  EXPECT_FALSE(w.banner()->isVisible());
}

TEST_F(WindowSafety, ALostRobotLinkShowsTheBannerAndTheSameStateInPanelAndStatusBar) {
  visgrasp::test::Pty pty;
  ASSERT_FALSE(pty.slavePath().empty());
  visgrasp::robot::RobotEndpoint robot;
  ASSERT_TRUE(robot.attachFd(pty.master(), false));
  WindowOptions o = demoOptions();
  o.robot = "serial:" + QString::fromStdString(pty.slavePath());
  MainWindow w(o);
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen(); }, 10000));
  using visgrasp::robot::LinkState;
  using visgrasp::robot::SerialLink;
  auto linkIs = [&](std::initializer_list<LinkState> states) {
    const auto s = shownTick(w);
    for (LinkState st : states)
      if (s && s->link_state == SerialLink::stateName(st)) return true;
    return false;
  };
  ASSERT_TRUE(QTest::qWaitFor([&] { return linkIs({LinkState::Streaming}); }, 10000));
  EXPECT_FALSE(w.banner()->isVisible());
  const QString streaming = SerialLink::stateName(LinkState::Streaming);
  EXPECT_TRUE(w.statusPanel()->linkText().contains(streaming));
  EXPECT_TRUE(w.serialPanel()->stateText().contains(streaming));

  robot.close();
  pty.closeAll();  // the device goes away
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        return linkIs({LinkState::Lost, LinkState::Reconnecting});
      },
      10000));
  EXPECT_TRUE(w.banner()->isVisible());
  EXPECT_TRUE(w.bannerText()->text().contains("Robot link lost: the robot is stopped."));
  const QString now = w.shownSnapshot()->link_state;
  EXPECT_TRUE(w.statusPanel()->linkText().contains(now))
      << w.statusPanel()->linkText().toStdString();
  EXPECT_TRUE(w.serialPanel()->stateText().contains(now))
      << w.serialPanel()->stateText().toStdString();
  EXPECT_EQ(w.shownSnapshot()->record.u, visgrasp::Command::Zero());
}

TEST_F(WindowSafety, APortErrorIsSaidInTheOperatorsWordsInTheSerialPanel) {
  // A device that went away (a pty whose robot side closed), under the run's robot link.
  visgrasp::test::Pty pty;
  ASSERT_FALSE(pty.slavePath().empty());
  visgrasp::robot::RobotEndpoint robot;
  ASSERT_TRUE(robot.attachFd(pty.master(), false));
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen(); }, 10000));
  auto* panel = w.serialPanel();
  panel->setPort(QString::fromStdString(pty.slavePath()));
  panel->connectLink();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return panel->state() == visgrasp::robot::LinkState::Streaming; }, 10000));
  EXPECT_TRUE(panel->errorText().isEmpty());
  robot.close();
  pty.closeAll();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !panel->errorText().isEmpty(); }, 5000));
  // In the operator's words (the port reports a resource or a read error), Qt's text after it.
  const QString said = panel->errorText();
  EXPECT_TRUE(
      said.contains(visgrasp::robot::SerialLink::portErrorText(QSerialPort::ResourceError)) ||
      said.contains(visgrasp::robot::SerialLink::portErrorText(QSerialPort::ReadError)))
      << said.toStdString();
  EXPECT_TRUE(said.contains(QString::fromStdString(pty.slavePath()) + ": ")) << said.toStdString();
  panel->disconnectLink();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen() && w.host().robot() == "sim"; },
                              10000));
  // A device that does not exist.
  panel->setPort("/dev/visgrasp-no-such-tty");
  panel->connectLink();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !panel->errorText().isEmpty(); }, 10000));
  EXPECT_TRUE(panel->errorText().contains("no such device")) << panel->errorText().toStdString();
}

TEST_F(WindowSafety, TheEmergencyStopIsLoggedOnce) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen(); }, 10000));
  moving(w);
  // The log's lines about the e-stop, of any kind (the engine's at once, the behaviour layer's
  // at the next tick, its switch into safety).
  auto entries = [&] {
    int n = 0;
    for (const QString& line : w.eventLog()->toPlainText().split('\n'))
      n += line.contains("emergency stop", Qt::CaseInsensitive);
    return n;
  };
  ASSERT_EQ(entries(), 0);
  QTest::keyClick(&w, Qt::Key_Escape);
  ASSERT_TRUE(w.engine()->emergencyStopped());
  w.host().sync();  // the engine has handled the stop and emitted its event
  ASSERT_TRUE(QTest::qWaitFor([&] { return entries() >= 1; }, 5000));
  // The next ticks: the behaviour layer sees the stop and switches into safety.
  for (int i = 0; i < 3; ++i) ASSERT_NE(shownTick(w), nullptr);
  ASSERT_EQ(w.shownSnapshot()->record.behavior, visgrasp::Behavior::Safety);
  QCoreApplication::processEvents();
  EXPECT_EQ(entries(), 1) << w.eventLog()->toPlainText().toStdString();
}

// With lens distortion the engine's features are pinhole pixels: the overlay draws them where
// the lens put them in the frame, and a pick on the frame becomes pinhole pixels again (#15).
TEST_F(WindowSafety, OverlaysAndPicksGoThroughTheLensDistortion) {
  MainWindow w(demoOptions());
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host().isOpen(); }, 10000));
  visgrasp::ParamSet p = w.engine()->params();
  p.set("camera.k1", -0.2);
  w.engine()->setParams(p);
  visgrasp::SnapshotPtr s;
  for (int i = 0; i < 60 && !(s && s->record.far_found); ++i) s = shownTick(w);
  ASSERT_TRUE(s && s->record.far_found);
  ASSERT_EQ(s->lens.k1, -0.2);
  const Eigen::Vector4d f = s->record.far;
  const cv::Point2d tl = visgrasp::vision::distortPoint(s->camera, s->lens, {f[0], f[1]});
  const Eigen::Vector4d drawn = w.videoView()->overlay().far;
  EXPECT_NEAR(drawn[0], tl.x, 1e-9);
  EXPECT_NEAR(drawn[1], tl.y, 1e-9);
  EXPECT_GT(std::abs(drawn[0] - f[0]) + std::abs(drawn[1] - f[1]), 0.5);  // the lens moved it
  // A rectangle picked on the frame: the engine receives its pinhole corners.
  visgrasp::DesiredFeatures sent;
  QObject::connect(w.desiredPanel(), &visgrasp::app::DesiredPanel::desiredEdited,
                   [&](const visgrasp::DesiredFeatures& d) { sent = d; });
  emit w.videoView()->desiredPicked(QRectF(QPointF(100, 80), QPointF(200, 300)),
                                    visgrasp::plot::VideoView::FeatureSet::Far);
  ASSERT_TRUE(sent.hasFar());
  const cv::Point2d back =
      visgrasp::vision::distortPoint(s->camera, s->lens, {sent.far[0], sent.far[1]});
  EXPECT_NEAR(back.x, 100, 1e-3);
  EXPECT_NEAR(back.y, 80, 1e-3);
  EXPECT_GT(std::abs(sent.far[0] - 100), 0.5);
}

#endif  // VISGRASP_HAVE_APP
