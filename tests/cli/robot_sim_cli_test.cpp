// visgrasp-cli robot-sim: the real binary on a pty, answered by the engine's SerialLink: the
// path on the first line, the handshake, states streaming, closing the port after N seconds, and
// bad arguments.
#include <gtest/gtest.h>

#include <QProcess>

#include "../robot/pty_fixture.h"
#include "cli_fixture.h"
#include "robot/serial_link.h"

namespace visgrasp {
namespace {

using test::waitFor;

TEST(RobotSimCli, PrintsItsPtyAndAnswersTheProtocolUntilItClosesThePort) {
  test::ensureApp();
  QProcess sim;
  sim.start(VISGRASP_CLI_PATH, {"robot-sim", "--pty", "--close-after", "2"});
  ASSERT_TRUE(sim.waitForStarted(10000));
  ASSERT_TRUE(waitFor([&] { return sim.canReadLine(); }, 20000))
      << sim.readAllStandardError().toStdString();
  const QString path = QString::fromLocal8Bit(sim.readLine()).trimmed();
  ASSERT_TRUE(path.startsWith("/dev/pts/")) << path.toStdString();

  robot::SerialLink link;
  std::vector<robot::HelloAck> hellos;
  int states = 0;
  QObject::connect(&link, &robot::SerialLink::helloReceived,
                   [&](const robot::HelloAck& a) { hellos.push_back(a); });
  QObject::connect(&link, &robot::SerialLink::stateReceived,
                   [&](const robot::RobotState&) { ++states; });
  link.open(robot::LinkSettings::fromParams(ParamSet{}, path));
  ASSERT_TRUE(waitFor([&] { return states >= 10; }, 10000))
      << robot::SerialLink::stateName(link.state()).toStdString();
  ASSERT_EQ(hellos.size(), 1u);
  EXPECT_EQ(hellos[0].firmwareName(), "robot-sim");
  EXPECT_EQ(hellos[0].capabilities, robot::kCapArm | robot::kCapGripper);
  // The demo scenario's robot starts with its arm at (-0.25, -0.1) rad.
  ASSERT_TRUE(link.snapshot().robot.has_value());
  EXPECT_NEAR(link.snapshot().robot->theta1, -0.25, 0.01);
  EXPECT_NEAR(link.snapshot().robot->theta2, -0.10, 0.01);
  // --close-after 2: the robot-sim closes the port and exits; the host does not stream on.
  ASSERT_TRUE(waitFor([&] { return sim.state() == QProcess::NotRunning; }, 10000));
  EXPECT_EQ(sim.exitCode(), 0) << sim.readAllStandardError().toStdString();
  EXPECT_TRUE(waitFor([&] { return link.state() != robot::LinkState::Streaming; }, 5000));
  link.close();
}

TEST(RobotSimCli, BadArgumentsAreRefused) {
  const test::CliResult share = test::runCli({"robot-sim", "--corrupt", "1.5"});
  EXPECT_EQ(share.exit_code, 2);
  EXPECT_TRUE(share.err.contains("between 0 and 1")) << share.err.toStdString();
  const test::CliResult scenario = test::runCli({"robot-sim", "--scenario", "/nonexistent.yaml"});
  EXPECT_EQ(scenario.exit_code, 2);
  EXPECT_TRUE(scenario.err.contains("/nonexistent.yaml")) << scenario.err.toStdString();
  const test::CliResult port = test::runCli({"robot-sim", "--port", "/dev/nonexistent-tty"});
  EXPECT_EQ(port.exit_code, 1);
  EXPECT_TRUE(port.err.contains("/dev/nonexistent-tty")) << port.err.toStdString();
}

}  // namespace
}  // namespace visgrasp
