// RobotEndpoint (the robot side of protocol v2) over a real pty, with the test playing the host
// byte by byte on the slave side: session rules, the robot-side watchdog, fault injection.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QTimer>
#include <cmath>

#include "pty_fixture.h"
#include "robot/robot_endpoint.h"

using namespace visgrasp::robot;
using visgrasp::test::Pty;
using visgrasp::test::RawHost;
using visgrasp::test::runFor;
using visgrasp::test::waitFor;

namespace {

class EndpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    visgrasp::test::ensureApp();
    robot_settings.firmware = "ep-test";
  }
  void start() {
    robot = std::make_unique<RobotEndpoint>(robot_settings);
    ASSERT_TRUE(robot->attachFd(pty.master(), false));
    QObject::connect(robot.get(), &RobotEndpoint::motorsStopped,
                     [this](StopReason r, std::uint32_t) {
                       stops.push_back(r);
                       if (stops.size() == 1 && apply_clock.isValid())
                         first_stop_after_apply_ms = apply_clock.elapsed();
                     });
    QObject::connect(robot.get(), &RobotEndpoint::velocityApplied,
                     [this](const VelocityCommand& u) {
                       applied.push_back(u);
                       apply_clock.start();
                     });
  }
  void TearDown() override {
    if (robot) QObject::disconnect(robot.get(), nullptr, nullptr, nullptr);
  }
  // Hello and its answer.
  HelloAck handshake(Hello hello = {250, 20}) {
    host.send(hello);
    auto ack = host.waitForMessage<HelloAck>([](const HelloAck&) { return true; }, 5000);
    EXPECT_TRUE(ack.has_value());
    return ack.value_or(HelloAck{});
  }

  // The first State the robot sends after it has handled every frame the host sent so far.
  std::optional<RobotState> nextState() {
    if (!waitFor([&] { return robot->stats().rx.frames >= host.framesSent(); }, 5000)) return {};
    const std::uint64_t after = robot->stats().frames_sent;  // tx seq of the next frame
    const auto f = host.waitForFrame(
        [&](const Frame& fr) {
          return std::holds_alternative<RobotState>(fr.message) && fr.seq >= after;
        },
        5000);
    if (!f) return {};
    return std::get<RobotState>(f->message);
  }
  std::uint16_t faultsNow() {
    const auto s = nextState();
    EXPECT_TRUE(s.has_value());
    return s ? s->faults : 0xFFFF;
  }

  Pty pty;
  RawHost host{pty.slave()};
  EndpointSettings robot_settings;
  std::unique_ptr<RobotEndpoint> robot;
  std::vector<StopReason> stops;
  std::vector<VelocityCommand> applied;
  // Timed in the signal handlers themselves: how late the test's wait loop notices a signal
  // (a loaded machine) does not enter the interval.
  QElapsedTimer apply_clock;  // since the last command the robot applied
  qint64 first_stop_after_apply_ms = -1;
};

}  // namespace

TEST_F(EndpointTest, WatchdogStopsTheMotorsWhenCommandsStop) {
  start();
  const HelloAck ack = handshake({250, 20});
  EXPECT_EQ(ack.command_timeout_ms, 250);
  EXPECT_EQ(ack.firmwareName(), "ep-test");
  host.send(VelocityCommand{1, 0.2f, 0.1f, 0, 0});
  ASSERT_TRUE(waitFor([&] { return applied.size() == 1; }, 5000));
  ASSERT_TRUE(waitFor([&] { return !stops.empty(); }, 5000));
  const qint64 after = first_stop_after_apply_ms;
  EXPECT_EQ(stops[0], StopReason::Watchdog);
  EXPECT_GE(after, 250 - 15);
  EXPECT_LE(after, 3 * 250 + 1000);  // generous: the test machine may be loaded
  EXPECT_EQ(robot->stats().watchdog_stops, 1u);
  // The robot says so: an Error, and the fault bit in its states.
  const auto err = host.waitForMessage<ErrorMessage>(
      [](const ErrorMessage& e) { return e.code == ErrorCode::CommandTimeout; }, 5000);
  ASSERT_TRUE(err.has_value());
  const auto faulted = host.waitForMessage<RobotState>(
      [](const RobotState& s) { return (s.faults & kFaultCommandTimeout) != 0; }, 5000);
  ASSERT_TRUE(faulted.has_value());
  EXPECT_EQ(faulted->last_command_seq, 1u);
  // The next command clears it.
  host.send(VelocityCommand{2, 0.1f, 0, 0, 0});
  const auto cleared = host.waitForMessage<RobotState>(
      [](const RobotState& s) { return s.faults == 0 && s.last_command_seq == 2; }, 5000);
  EXPECT_TRUE(cleared.has_value());
}

TEST_F(EndpointTest, HeartbeatsFeedTheWatchdogUntilTheyStop) {
  start();
  handshake({200, 20});
  host.send(VelocityCommand{1, 0.2f, 0, 0, 0});
  ASSERT_TRUE(waitFor([&] { return applied.size() == 1; }, 5000));
  QTimer beat;
  QObject::connect(&beat, &QTimer::timeout, [&] { host.send(Heartbeat{}); });
  beat.start(50);
  runFor(600);  // three watchdog periods of heartbeats only
  EXPECT_TRUE(stops.empty());
  beat.stop();
  QElapsedTimer since;
  since.start();
  ASSERT_TRUE(waitFor([&] { return !stops.empty(); }, 5000));
  EXPECT_EQ(stops[0], StopReason::Watchdog);
  EXPECT_LE(since.elapsed(), 3 * 200 + 1000);  // its period, with room for a loaded machine
}

TEST_F(EndpointTest, CommandsBeforeHelloAreRefusedButStopIsObeyed) {
  start();
  host.send(VelocityCommand{7, 0.3f, 0, 0, 0});
  const auto err = host.waitForMessage<ErrorMessage>(
      [](const ErrorMessage& e) { return e.code == ErrorCode::NotReady; }, 5000);
  ASSERT_TRUE(err.has_value());
  EXPECT_TRUE(applied.empty());
  host.send(StopCommand{8});
  ASSERT_TRUE(waitFor([&] { return !stops.empty(); }, 5000));
  EXPECT_EQ(stops[0], StopReason::StopCommand);
  EXPECT_EQ(robot->lastCommandSeq(), 8u);
  // No session, no states.
  runFor(100);
  host.poll();
  for (const Frame& f : host.received) EXPECT_NE(typeOf(f.message), MessageType::State);
}

TEST_F(EndpointTest, NonFiniteVelocityIsRejectedAndStops) {
  start();
  handshake();
  host.send(VelocityCommand{1, 0.2f, 0, 0, 0});
  host.send(VelocityCommand{2, 0.2f, std::numeric_limits<float>::infinity(), 0, 0});
  ASSERT_TRUE(waitFor([&] { return !stops.empty(); }, 5000));
  EXPECT_EQ(stops[0], StopReason::InvalidCommand);
  ASSERT_EQ(applied.size(), 1u);
  EXPECT_TRUE(host.waitForMessage<ErrorMessage>(
      [](const ErrorMessage& e) { return e.code == ErrorCode::InvalidCommand; }, 5000));
  EXPECT_TRUE(host.waitForMessage<RobotState>(
      [](const RobotState& s) { return (s.faults & kFaultInvalidCommand) != 0; }, 5000));
}

TEST_F(EndpointTest, HelloAsksForTimingWithinLimits) {
  start();
  HelloAck ack = handshake({0, 0});
  EXPECT_EQ(ack.command_timeout_ms, robot_settings.default_command_timeout_ms);
  EXPECT_EQ(ack.state_period_ms, robot_settings.default_state_period_ms);
  ack = handshake({10, 5000});
  EXPECT_EQ(ack.command_timeout_ms, 50);
  EXPECT_EQ(ack.state_period_ms, 1000);
  EXPECT_EQ(ack.capabilities, kCapArm | kCapGripper);
  EXPECT_EQ(ack.range_sensors, 2);
}

TEST_F(EndpointTest, ResynchronisesAfterLineNoise) {
  start();
  host.sendBytes({0x55, 0xAA, 0x13, 0x37, 0x01, 0x02});  // noise, no delimiter
  host.sendBytes({0x00});                                // a flush, as the host does
  handshake();
  host.sendBytes(std::vector<std::uint8_t>(300, 0x42));  // an oversize run
  host.send(VelocityCommand{1, 0.1f, 0, 0, 0});          // lost with it
  host.send(VelocityCommand{2, 0.1f, 0, 0, 0});          // received
  ASSERT_TRUE(waitFor([&] { return !applied.empty(); }, 5000));
  EXPECT_EQ(applied[0].seq, 2u);
  const DecoderStats& rx = robot->stats().rx;
  EXPECT_EQ(rx.resyncs, 2u);
  EXPECT_EQ(rx.oversize, 1u);
}

TEST_F(EndpointTest, InjectedDropsAreSeededAndCounted) {
  robot_settings.faults.tx_drop = 0.5;
  robot_settings.faults.seed = 7;
  robot_settings.default_state_period_ms = 5;
  start();
  host.send(Hello{250, 5});
  ASSERT_TRUE(waitFor([&] { return robot->stats().frames_sent >= 60; }, 10000));
  robot->setSilent(true);
  runFor(30);
  host.poll();
  const EndpointStats& s = robot->stats();
  EXPECT_EQ(host.received.size(), s.frames_sent - s.dropped);
  EXPECT_GT(s.dropped, s.frames_sent / 4);
  EXPECT_LT(s.dropped, 3 * s.frames_sent / 4);
  // Same seed, same choices.
  std::mt19937_64 rng(7);
  std::uint64_t expected = 0;
  for (std::uint64_t i = 0; i < s.frames_sent; ++i) {
    expected += std::uniform_real_distribution<double>(0.0, 1.0)(rng) < 0.5;
  }
  EXPECT_EQ(s.dropped, expected);
}

// A good frame of protocol v1 (here a v1 Hello, 4 payload bytes) is answered with
// Error(UnsupportedVersion) saying which version this robot speaks; no session opens.
TEST_F(EndpointTest, ForeignVersionIsAnsweredWithUnsupportedVersion) {
  start();
  std::vector<std::uint8_t> raw = {1, 0x01, 0, 0, 0xFA, 0, 0x14, 0};
  const std::uint32_t crc = crc32c(raw);
  for (int i = 0; i < 4; ++i) raw.push_back(std::uint8_t(crc >> (8 * i)));
  std::vector<std::uint8_t> wire(raw.size() + 2);
  wire.resize(cobsEncode(raw, wire));
  wire.push_back(0);
  host.sendBytes(wire);
  const auto err =
      host.waitForMessage<ErrorMessage>([](const ErrorMessage&) { return true; }, 5000);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code, ErrorCode::UnsupportedVersion);
  EXPECT_EQ(err->text(), "this robot speaks protocol v2");
  EXPECT_FALSE(robot->sessionOpen());
  EXPECT_EQ(robot->stats().rx.bad_version, 1u);
}

TEST_F(EndpointTest, HelloAckEchoesTheNonceAndGivesTheRobotsIdentity) {
  robot_settings.robot_id = 4242;
  start();
  const HelloAck ack = handshake({250, 20, 0xC0FFEE01u});
  EXPECT_EQ(ack.protocol_version, 2);
  EXPECT_EQ(ack.nonce, 0xC0FFEE01u);
  EXPECT_EQ(ack.robot_id, 4242u);
  EXPECT_EQ(ack.firmwareName(), "ep-test");
}

// A Gripper action other than open/close is an invalid command: stop, INVALID_COMMAND,
// Error(InvalidCommand); the gripper is not commanded and the command's seq not applied.
TEST_F(EndpointTest, UnknownGripperActionIsRejectedAsAnInvalidCommand) {
  start();
  handshake();
  int gripper_commands = 0;
  QObject::connect(robot.get(), &RobotEndpoint::gripperCommanded,
                   [&](GripperAction, std::uint32_t) { ++gripper_commands; });
  host.send(VelocityCommand{1, 0.2f, 0, 0, 0});
  host.send(GripperCommand{2, GripperAction(7)});
  ASSERT_TRUE(waitFor([&] { return !stops.empty(); }, 5000));
  EXPECT_EQ(stops[0], StopReason::InvalidCommand);
  const auto err =
      host.waitForMessage<ErrorMessage>([](const ErrorMessage&) { return true; }, 5000);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code, ErrorCode::InvalidCommand);
  const auto s = nextState();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->faults, kFaultInvalidCommand);
  EXPECT_EQ(s->last_command_seq, 1u);
  EXPECT_EQ(gripper_commands, 0);
}

// docs/protocol.md section 3: a Hello starts a clean session (motors stopped, watchdog re-armed,
// COMMAND_TIMEOUT and INVALID_COMMAND cleared); COMMAND_TIMEOUT clears with the next accepted
// Velocity, INVALID_COMMAND with the next accepted command; a Heartbeat clears neither; the
// watchdog sends Error(CommandTimeout) only when the last applied Velocity was non-zero.
TEST_F(EndpointTest, FaultBitsClearAsDocumented) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  start();
  handshake({500, 10});
  host.send(VelocityCommand{1, 0.2f, 0, 0, 0});
  ASSERT_TRUE(waitFor([&] { return applied.size() == 1; }, 5000));
  handshake({500, 10});  // a Hello stops a moving robot
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0], StopReason::NewSession);

  // Idle: the watchdog sets COMMAND_TIMEOUT, and says nothing (the robot was not moving).
  const std::size_t seen = host.received.size();
  ASSERT_TRUE(host.waitForMessage<RobotState>(
      [](const RobotState& s) { return (s.faults & kFaultCommandTimeout) != 0; }, 5000));
  for (std::size_t i = seen; i < host.received.size(); ++i)
    EXPECT_FALSE(std::holds_alternative<ErrorMessage>(host.received[i].message));
  EXPECT_EQ(robot->stats().watchdog_stops, 0u);

  host.send(VelocityCommand{2, kInf, 0, 0, 0});
  EXPECT_EQ(faultsNow(), kFaultCommandTimeout | kFaultInvalidCommand);
  host.send(Heartbeat{});
  EXPECT_EQ(faultsNow(), kFaultCommandTimeout | kFaultInvalidCommand);
  host.send(StopCommand{3});
  EXPECT_EQ(faultsNow(), kFaultCommandTimeout);
  host.send(VelocityCommand{4, kInf, 0, 0, 0});
  host.send(GripperCommand{5, GripperAction::Close});
  EXPECT_EQ(faultsNow(), kFaultCommandTimeout);
  host.send(VelocityCommand{6, 0, 0, 0, 0});
  EXPECT_EQ(faultsNow(), 0);

  // Both bits, then a Hello clears them.
  ASSERT_TRUE(host.waitForMessage<RobotState>(
      [](const RobotState& s) { return (s.faults & kFaultCommandTimeout) != 0; }, 5000));
  host.send(VelocityCommand{7, kInf, 0, 0, 0});
  EXPECT_EQ(faultsNow(), kFaultCommandTimeout | kFaultInvalidCommand);
  host.send(Hello{500, 10, 1});
  EXPECT_EQ(faultsNow(), 0);
}
