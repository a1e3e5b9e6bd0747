// A `visgrasp-cli run` told to exit (issue 14): Ctrl-C, SIGTERM or SIGHUP mid-approach, and the
// robot on the other end of a real pty receives a Stop before the port closes; the recording is
// closed cleanly. The robot is the simulator's firmware in this process, the host the real binary.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <csignal>

#include "../robot/pty_fixture.h"
#include "runtime/sim_firmware.h"
#include "sim/scenario.h"
#include "visgrasp_paths.h"
#include "visgrasp_test_paths.h"

namespace visgrasp {
namespace {

using test::waitFor;

const std::string kScenario = std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/demo.yaml";

class RunSignalTest : public ::testing::TestWithParam<int> {};

TEST_P(RunSignalTest, TheRobotGetsAStopBeforeThePortClosesAndTheRecordingIsComplete) {
  test::ensureApp();
  SimFirmware firmware(loadScenario(kScenario).world, robot::EndpointSettings{});
  QString path, error;
  ASSERT_TRUE(firmware.endpoint().openPty(&path, &error)) << error.toStdString();
  firmware.start();
  // What the robot saw, in order: moving commands, then the Stop, then the line closing.
  QStringList seen;
  QObject::connect(&firmware.endpoint(), &robot::RobotEndpoint::velocityApplied,
                   [&](const robot::VelocityCommand& u) {
                     if (u.v != 0 || u.w != 0) seen << "moving";
                   });
  QObject::connect(&firmware.endpoint(), &robot::RobotEndpoint::motorsStopped,
                   [&](robot::StopReason r, std::uint32_t) {
                     seen << (r == robot::StopReason::StopCommand ? "stop" : "other stop");
                   });
  QObject::connect(&firmware.endpoint(), &robot::RobotEndpoint::hostHungUp,
                   [&] { seen << "closed"; });

  QTemporaryDir dir;
  const QString record = dir.filePath("run");
  QProcess host;
  host.start(VISGRASP_CLI_PATH,
             {"run", "--source", QString::fromStdString("sim:" + kScenario), "--robot",
              "serial:" + path, "--record", record, "--duration", "60"});
  ASSERT_TRUE(host.waitForStarted(5000));
  ASSERT_TRUE(waitFor([&] { return seen.count("moving") >= 10; }, 30000))
      << host.readAllStandardError().toStdString();
  ::kill(pid_t(host.processId()), GetParam());
  ASSERT_TRUE(waitFor([&] { return host.state() == QProcess::NotRunning; }, 10000));
  ASSERT_TRUE(waitFor([&] { return seen.contains("closed"); }, 5000))
      << seen.join(" ").toStdString();
  // The last thing before the line closed was the host's Stop; nothing moved after it.
  const qsizetype closed = seen.indexOf("closed");
  const qsizetype stop = seen.lastIndexOf("stop", closed);
  ASSERT_GE(stop, 0) << seen.join(" ").toStdString();
  EXPECT_EQ(seen.mid(stop + 1, closed - stop - 1).count("moving"), 0);
  EXPECT_EQ(host.exitCode(), 128 + GetParam());
  const QString err = host.readAllStandardError();
  EXPECT_TRUE(err.contains("stopping the robot")) << err.toStdString();
  EXPECT_TRUE(QString(host.readAllStandardOutput()).contains("\"outcome\":\"interrupted\""));
  // The recording was closed: its run file says how it ended, its telemetry is whole.
  EXPECT_TRUE(QFile::exists(record + "/run.json"))
      << QDir(record).entryList().join(" ").toStdString();
  QFile telemetry(record + "/telemetry.csv");
  ASSERT_TRUE(telemetry.open(QIODevice::ReadOnly));
  const QByteArray csv = telemetry.readAll();
  EXPECT_GT(csv.count('\n'), 10);
  EXPECT_TRUE(csv.endsWith('\n'));
  EXPECT_EQ(firmware.applied(), Command::Zero());
}

INSTANTIATE_TEST_SUITE_P(Signals, RunSignalTest, ::testing::Values(SIGINT, SIGTERM, SIGHUP),
                         [](const auto& info) {
                           return std::string(info.param == SIGINT    ? "SIGINT"
                                              : info.param == SIGTERM ? "SIGTERM"
                                                                      : "SIGHUP");
                         });

}  // namespace
}  // namespace visgrasp
