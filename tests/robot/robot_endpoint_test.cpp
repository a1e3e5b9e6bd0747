// RobotEndpoint (the robot side of protocol v1) over a real pty, with the test playing the host
// byte by byte on the slave side: session rules, the robot-side watchdog, fault injection.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QTimer>
#include <cmath>

#include "pty_fixture.h"
#include "robot/robot_endpoint.h"

using namespace visgrasp::robot;
using visgrasp::test::Pty;
using visgrasp::test::runFor;
using visgrasp::test::waitFor;

namespace {

// The host's end of the pty, driven by hand.
class RawHost {
 public:
  explicit RawHost(const Pty& pty) : fd_(pty.slave()) {}
  void send(const Message& m) { ASSERT_TRUE(Pty::writeAll(fd_, encodeFrame(m, seq_++))); }
  void sendBytes(const std::vector<std::uint8_t>& b) { ASSERT_TRUE(Pty::writeAll(fd_, b)); }
  void poll() {
    Pty::drain(fd_, decoder_, [this](const Frame& f) { received.push_back(f); });
  }
  // Waits for a received message satisfying pred.
  template <class T, class Pred>
  std::optional<T> waitForMessage(Pred pred, int timeout_ms) {
    std::optional<T> found;
    waitFor(
        [&] {
          poll();
          for (; checked_ < received.size(); ++checked_) {
            const auto* m = std::get_if<T>(&received[checked_].message);
            if (m && pred(*m)) {
              found = *m;
              ++checked_;
              return true;
            }
          }
          return false;
        },
        timeout_ms);
    return found;
  }
  std::vector<Frame> received;

 private:
  int fd_;
  std::uint16_t seq_ = 0;
  std::size_t checked_ = 0;
  Decoder decoder_;
};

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

  Pty pty;
  RawHost host{pty};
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
  EXPECT_LE(after, 250 + 300);  // generous: the test machine may be loaded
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
  EXPECT_LE(since.elapsed(), 200 + 300);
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
