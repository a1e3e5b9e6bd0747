// SIGTERM, SIGINT and SIGHUP to the real `visgrasp` window (offscreen, the simulator's demo
// driving a robot on a pty, recording): the robot gets a Stop, the recording is closed and
// complete, the exit code is 0 (issue 14). Compiles to nothing without the window's binary.
#if defined(VISGRASP_HAVE_APP) && defined(VISGRASP_GUI_PATH)
#include <gtest/gtest.h>
#include <signal.h>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "app/source_dialog.h"
#include "robot/pty_fixture.h"
#include "robot/robot_endpoint.h"

namespace {

// The telemetry rows (lines after the header) of a run folder, and whether the file ends with a
// complete line.
int telemetryRows(const QString& dir, bool* complete = nullptr) {
  QFile f(dir + "/telemetry.csv");
  if (!f.open(QIODevice::ReadOnly)) return -1;
  const QByteArray all = f.readAll();
  if (complete) *complete = all.endsWith('\n');
  return int(all.count('\n')) - 1;
}

class WindowSignal : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(WindowSignal, StopsTheRobotClosesTheRecordingAndQuits) {
  const int sig = GetParam();
  visgrasp::test::Pty pty;
  ASSERT_FALSE(pty.slavePath().empty());
  visgrasp::robot::RobotEndpoint robot;
  ASSERT_TRUE(robot.attachFd(pty.master(), false));
  int stops = 0;
  QObject::connect(&robot, &visgrasp::robot::RobotEndpoint::motorsStopped,
                   [&](visgrasp::robot::StopReason r, std::uint32_t) {
                     if (r == visgrasp::robot::StopReason::StopCommand) ++stops;
                   });

  QTemporaryDir tmp;
  const QString run = tmp.filePath("run");
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("QT_QPA_PLATFORM", "offscreen");
  env.insert("HOME", tmp.path());  // the window's settings stay here
  env.insert("XDG_CONFIG_HOME", tmp.filePath("config"));
  p.setProcessEnvironment(env);
  p.start(VISGRASP_GUI_PATH,
          {"--source", "sim:" + visgrasp::app::demoScenario(), "--robot",
           "serial:" + QString::fromStdString(pty.slavePath()), "--record", run});
  ASSERT_TRUE(p.waitForStarted(10000));
  // Running: the robot has its session and the recording has rows.
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return robot.sessionOpen() && telemetryRows(run) >= 3; }, 30000))
      << p.readAllStandardError().toStdString();
  const int stops_before = stops;

  ASSERT_EQ(::kill(pid_t(p.processId()), sig), 0);
  ASSERT_TRUE(QTest::qWaitFor([&] { return p.state() == QProcess::NotRunning; }, 20000));
  const QString err = QString::fromLocal8Bit(p.readAllStandardError());
  EXPECT_EQ(p.exitStatus(), QProcess::NormalExit) << err.toStdString();
  EXPECT_EQ(p.exitCode(), 0) << err.toStdString();
  EXPECT_TRUE(err.contains("stopping the robot")) << err.toStdString();
  // A Stop reached the robot after the signal.
  EXPECT_TRUE(QTest::qWaitFor([&] { return stops > stops_before; }, 5000));

  // The recording is closed: run.json finished, its tick count the telemetry's rows.
  QFile json(run + "/run.json");
  ASSERT_TRUE(json.open(QIODevice::ReadOnly));
  const QJsonObject o = QJsonDocument::fromJson(json.readAll()).object();
  EXPECT_TRUE(o["finished"].toBool());
  EXPECT_FALSE(o["end_time"].toString().isEmpty());
  bool complete = false;
  EXPECT_EQ(telemetryRows(run, &complete), o["ticks"].toInt());
  EXPECT_TRUE(complete);
}

INSTANTIATE_TEST_SUITE_P(Signals, WindowSignal, ::testing::Values(SIGTERM, SIGINT, SIGHUP),
                         [](const auto& info) {
                           return std::string(info.param == SIGTERM  ? "SIGTERM"
                                              : info.param == SIGINT ? "SIGINT"
                                                                     : "SIGHUP");
                         });

#endif
