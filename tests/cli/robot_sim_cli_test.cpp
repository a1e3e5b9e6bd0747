// visgrasp-cli robot-sim: the real binary on a pty, answered by the engine's SerialLink or by
// hand frame by frame: the path on the first line, the handshake, states streaming, closing the
// port after N seconds, a new world for a new host, a clean exit on signals, and bad arguments.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <termios.h>
#include <unistd.h>

#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>

#include "../robot/pty_fixture.h"
#include "cli_fixture.h"
#include "robot/serial_link.h"
#include "visgrasp_paths.h"
#include "visgrasp_test_paths.h"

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

// A robot-sim process and the host's end of its pty, opened raw for a RawHost.
class RobotSim {
 public:
  explicit RobotSim(const QStringList& args) {
    test::ensureApp();
    process.start(VISGRASP_CLI_PATH, QStringList{"robot-sim", "--pty"} + args);
    if (!process.waitForStarted(10000) || !waitFor([&] { return process.canReadLine(); }, 20000)) {
      ADD_FAILURE() << "robot-sim did not start: " << process.readAllStandardError().toStdString();
      return;
    }
    path = QString::fromLocal8Bit(process.readLine()).trimmed();
    fd = ::open(path.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) {
      ADD_FAILURE() << "cannot open " << path.toStdString();
      return;
    }
    termios t{};
    ::tcgetattr(fd, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(fd, TCSANOW, &t);
  }
  ~RobotSim() {
    if (fd >= 0) ::close(fd);
    if (process.state() != QProcess::NotRunning) {
      process.kill();
      process.waitForFinished(5000);
    }
  }
  QProcess process;
  QString path;
  int fd = -1;
};

// Hello with this nonce; its HelloAck and the first State after it.
robot::RobotState hello(test::RawHost& host, std::uint32_t nonce) {
  host.send(robot::Hello{250, 20, nonce});
  const auto ack = host.waitForMessage<robot::HelloAck>(
      [&](const robot::HelloAck& a) { return a.nonce == nonce; }, 10000);
  EXPECT_TRUE(ack.has_value()) << "no HelloAck for nonce " << nonce;
  const auto s =
      host.waitForMessage<robot::RobotState>([](const robot::RobotState&) { return true; }, 10000);
  EXPECT_TRUE(s.has_value());
  return s.value_or(robot::RobotState{});
}

// Drives forward with the arm moving and the gripper closing until the wheels have turned and
// the gripper has moved; returns the State that showed it.
robot::RobotState drive(test::RawHost& host) {
  std::uint32_t seq = 100;
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, [&] {
    host.send(robot::VelocityCommand{++seq, 0.2f, 0, 0.2f, 0});
    host.send(robot::GripperCommand{seq, robot::GripperAction::Close});
  });
  tick.start(40);
  const auto s = host.waitForMessage<robot::RobotState>(
      [](const robot::RobotState& st) {
        return st.left_ticks > 100 && st.gripper != robot::GripperState::Open;
      },
      20000);
  tick.stop();
  EXPECT_TRUE(s.has_value()) << "the robot did not move";
  return s.value_or(robot::RobotState{});
}

// docs/protocol.md section 7: a Hello with a new nonce (a new host) gets the scenario's start and
// a robot clock from 0; the same nonce again (the host re-handshaking) keeps the world.
TEST(RobotSimCli, ANewHostGetsANewWorldAndTheSameHostKeepsIt) {
  RobotSim sim({});
  ASSERT_GE(sim.fd, 0);
  test::RawHost host(sim.fd);
  const robot::RobotState first = hello(host, 111);
  EXPECT_EQ(first.left_ticks, 0);
  EXPECT_LT(first.time_us, 1'000'000u) << "the clock starts with the first host's Hello";
  const robot::RobotState moved = drive(host);

  const robot::RobotState same = hello(host, 111);
  EXPECT_GE(same.left_ticks, moved.left_ticks);
  EXPECT_GT(same.time_us, moved.time_us);
  EXPECT_NE(same.gripper, robot::GripperState::Open);

  const robot::RobotState fresh = hello(host, 222);
  EXPECT_EQ(fresh.left_ticks, 0);
  EXPECT_EQ(fresh.right_ticks, 0);
  EXPECT_NEAR(fresh.theta1, -0.25, 0.01);  // the demo scenario's start arm
  EXPECT_NEAR(fresh.theta2, -0.10, 0.01);
  EXPECT_EQ(fresh.gripper, robot::GripperState::Open);
  EXPECT_EQ(fresh.last_command_seq, 0u);
  EXPECT_LT(fresh.time_us, moved.time_us);
}

TEST(RobotSimCli, KeepWorldCarriesTheWorldOverToANewHost) {
  RobotSim sim({"--keep-world"});
  ASSERT_GE(sim.fd, 0);
  test::RawHost host(sim.fd);
  hello(host, 111);
  const robot::RobotState moved = drive(host);
  const robot::RobotState other = hello(host, 222);
  EXPECT_GE(other.left_ticks, moved.left_ticks);
  EXPECT_GT(other.time_us, moved.time_us);
}

// SIGINT, SIGTERM, SIGHUP: motors stopped, the pty closed, the --link symlink removed, exit 0.
TEST(RobotSimCli, ExitsCleanlyOnSignals) {
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    SCOPED_TRACE(::strsignal(sig));
    QTemporaryDir dir;
    const QString link = dir.filePath("robot");
    RobotSim sim({"--link", link});
    ASSERT_GE(sim.fd, 0);
    EXPECT_EQ(QFileInfo(link).symLinkTarget(), sim.path);
    test::RawHost host(sim.fd);
    hello(host, 7);
    host.send(robot::VelocityCommand{1, 0.2f, 0, 0, 0});
    ASSERT_TRUE(host.waitForMessage<robot::RobotState>(
        [](const robot::RobotState& s) { return s.last_command_seq == 1; }, 10000));
    ASSERT_EQ(::kill(pid_t(sim.process.processId()), sig), 0);
    ASSERT_TRUE(waitFor([&] { return sim.process.state() == QProcess::NotRunning; }, 10000));
    const std::string err = sim.process.readAllStandardError().toStdString();
    EXPECT_EQ(sim.process.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(sim.process.exitCode(), 0) << err;
    EXPECT_NE(err.find("motors stopped, port closed"), std::string::npos) << err;
    EXPECT_FALSE(QFileInfo(link).isSymLink());
    // The pty is gone: the host's side reads end-of-file or EIO, not "try again".
    std::uint8_t b;
    EXPECT_TRUE(waitFor(
        [&] {
          const ssize_t n = ::read(sim.fd, &b, 1);
          return n == 0 || (n < 0 && errno == EIO);
        },
        5000));
  }
}

// The engine grasps the demo's can through the robot-sim binary, the firmware core behind a pty:
// `visgrasp-cli run --robot serial:` against `visgrasp-cli robot-sim`, two processes, as
// docs/protocol.md section 7 and docs/firmware.md (bench test) show it.
TEST(RobotSimCli, TheEngineGraspsTheCanThroughIt) {
  test::ensureApp();
  QTemporaryDir dir;
  const QString link = dir.filePath("robot");
  QProcess sim;
  sim.start(VISGRASP_CLI_PATH, {"robot-sim", "--pty", "--link", link});
  ASSERT_TRUE(sim.waitForStarted(10000));
  ASSERT_TRUE(waitFor([&] { return sim.canReadLine(); }, 20000))
      << sim.readAllStandardError().toStdString();
  const QString scenario = QString(VISGRASP_RESOURCE_DIR) + "/scenarios/demo.yaml";
  const test::CliResult run = test::runCli(
      {"run", "--source", "sim:" + scenario, "--robot", "serial:" + link, "--duration", "60"},
      180000);
  sim.terminate();
  EXPECT_TRUE(sim.waitForFinished(10000));
  ASSERT_EQ(run.exit_code, 0) << run.err.toStdString();
  const QList<QByteArray> lines = run.out.trimmed().split('\n');
  const QJsonObject summary = QJsonDocument::fromJson(lines.last()).object();
  EXPECT_EQ(summary["outcome"].toString(), "grasped") << lines.last().toStdString();
  const QJsonObject line = summary["link"].toObject();
  EXPECT_GT(line["frames_received"].toDouble(), 100);
  EXPECT_EQ(line["bad_frames"].toDouble(), 0);
  EXPECT_EQ(line["reconnects"].toDouble(), 0);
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
