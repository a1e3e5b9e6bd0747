// What the host believes of the robot, and when it lets it move (issue 14): no velocity without a
// fresh State of this session, States checked before they are believed, the same robot or
// nobody, a state period the watchdog can watch, and a line whose timing does not depend on the
// caller's thread. Real ptys; the robot is either the reference RobotEndpoint or a peer written
// here byte by byte (for what no correct robot would send).
#include <gtest/gtest.h>

#include <QSocketNotifier>
#include <QThread>
#include <climits>
#include <cmath>
#include <mutex>
#include <thread>

#include "robot/robot_endpoint.h"
#include "robot/serial_link.h"
#include "robot_fixture.h"

using namespace visgrasp::robot;
using visgrasp::Command;
using visgrasp::test::Pty;
using visgrasp::test::runFor;
using visgrasp::test::waitFor;

namespace {

// A robot written by hand on the pty's master: it answers each Hello with `ack` (the nonce
// echoed unless told otherwise) and sends whatever the test asks; it records what the host sent.
class RawRobot : public QObject {
 public:
  explicit RawRobot(const Pty& pty) : fd_(pty.master()) {
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
    notifier_ = std::make_unique<QSocketNotifier>(fd_, QSocketNotifier::Read);
    connect(notifier_.get(), &QSocketNotifier::activated, this, [this] { poll(); });
    ack.setFirmwareName("raw-robot");
    ack.robot_id = 7;
  }
  void send(const Message& m) { ASSERT_TRUE(Pty::writeAll(fd_, encodeFrame(m, seq_++))); }
  void sendBytes(const std::vector<std::uint8_t>& b) { ASSERT_TRUE(Pty::writeAll(fd_, b)); }
  void poll() {
    Pty::drain(fd_, decoder_, [this](const Frame& f) {
      received.push_back(f);
      if (const auto* h = std::get_if<Hello>(&f.message); h && answer) {
        HelloAck a = ack;
        a.nonce = h->nonce + nonce_offset;
        send(a);
      }
    });
  }
  int count(MessageType t) const {
    return int(std::count_if(received.begin(), received.end(),
                             [t](const Frame& f) { return typeOf(f.message) == t; }));
  }

  HelloAck ack;
  bool answer = true;
  std::uint32_t nonce_offset = 0;  // != 0: answers with another nonce than the Hello's
  std::vector<Frame> received;

 private:
  int fd_;
  std::uint16_t seq_ = 0;
  Decoder decoder_;
  std::unique_ptr<QSocketNotifier> notifier_;
};

RobotState plausible() {
  RobotState s;
  s.time_us = 1'000'000;
  s.left_ticks = 1000;
  s.right_ticks = -1000;
  s.theta1 = 0.1f;
  s.theta2 = -0.2f;
  s.range_count = 2;
  s.ranges = {0.5f, 0.0f};
  return s;
}

}  // namespace

TEST(LinkSafety, ImplausibleStatesAreRefusedNamingTheFieldAndValue) {
  const StateLimits limits = StateLimits::fromParams(visgrasp::ParamSet{});
  // The declared joint range (shoulder +-30 deg) plus the 5 deg margin.
  EXPECT_NEAR(limits.theta1_max, 35 * M_PI / 180, 1e-9);
  EXPECT_NEAR(limits.theta2_min, -95 * M_PI / 180, 1e-9);
  const RobotState prev = plausible();
  auto check = [&](const RobotState& s, const RobotState* p = nullptr, double host_dt = 0.02) {
    return SerialLink::implausible(s, p, host_dt, limits, 2).toStdString();
  };
  EXPECT_EQ(check(prev), "");
  RobotState s = prev;
  s.theta1 = 1e30f;
  EXPECT_NE(check(s).find("theta1 = 1e+30"), std::string::npos) << check(s);
  s = prev;
  s.theta2 = NAN;
  EXPECT_NE(check(s).find("theta2 = nan"), std::string::npos) << check(s);
  s = prev;
  s.theta1 = 0.6f;  // past 30 deg, within the margin: an overshoot a real arm may report
  EXPECT_EQ(check(s), "");
  s = prev;
  s.range_count = 1;
  EXPECT_NE(check(s).find("1 range readings where HelloAck announced 2"), std::string::npos);
  s = prev;
  s.ranges[1] = -1;
  EXPECT_NE(check(s).find("range[1] = -1"), std::string::npos) << check(s);

  // Deltas against the previous State of the session.
  s = prev;
  s.time_us += 20'000;
  s.left_ticks += 1 << 30;  // the +2^30 that put the odometry 53 m off
  EXPECT_NE(check(s, &prev).find("left_ticks jumped by 1073741824 counts in 70 ms"),
            std::string::npos)
      << check(s, &prev);
  s = prev;
  s.time_us += 20'000;
  // Full speed ahead (0.3 m/s) for 20 ms is 52 counts a wheel: plausible.
  s.left_ticks += 52;
  s.right_ticks += 52;
  EXPECT_EQ(check(s, &prev), "");
  // The counts and the clock wrap: not a jump.
  RobotState before = prev, after = prev;
  before.left_ticks = INT_MAX - 10;
  before.time_us = 0xFFFFFF00u;
  after.left_ticks = INT_MIN + 10;  // 21 counts on
  after.time_us = 0x00004000u;
  EXPECT_EQ(check(after, &before), "");
  // The clock goes back.
  s = prev;
  s.time_us -= 1000;
  EXPECT_NE(check(s, &prev).find("time_us = 999000 went back from 1000000"), std::string::npos)
      << check(s, &prev);
  // A clock that leaps an hour ahead does not excuse a jump of the counts: the host waited 20 ms.
  s = prev;
  s.time_us += 1'800'000'000u;
  s.right_ticks += 100000;
  EXPECT_NE(check(s, &prev).find("right_ticks jumped"), std::string::npos) << check(s, &prev);
}

TEST_F(LinkTest, NoVelocityIsSentWithoutAStateOfThisSession) {
  // The robot answers Hello but sends garbage instead of States: the link streams (HelloAck) for
  // a watchdog period, and in that time the engine's commands (every 10 ms) must not go out.
  robot.reset();
  RawRobot raw(*pty);
  openHost();
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Streaming; }, 5000));
  int refused = 0;
  std::uint32_t seq = 0;
  waitFor(
      [&] {
        raw.sendBytes({0x13, 0x37, 0x42, 0x00, 0xFF, 0x01, 0x00});
        if (!host.sendVelocity(Command(0.2, 0, 0, 0), ++seq)) ++refused;
        runFor(10);
        return host.state() != LinkState::Streaming;
      },
      3000);
  EXPECT_EQ(host.state(), LinkState::Lost);  // no State within the watchdog
  EXPECT_GT(refused, 10);
  EXPECT_EQ(refused, int(seq));
  EXPECT_EQ(host.stats().held_commands, std::uint64_t(refused));
  runFor(50);
  raw.poll();
  EXPECT_EQ(raw.count(MessageType::Velocity), 0);
  EXPECT_GE(raw.count(MessageType::Hello), 1);
}

TEST_F(LinkTest, AHelloAckWithAnotherNonceIsNotBelieved) {
  robot.reset();
  RawRobot raw(*pty);
  raw.nonce_offset = 1;  // a stale answer, or another host's session
  bool streamed = false;
  QObject::connect(&host, &SerialLink::linkStateChanged,
                   [&](LinkState s, const QString&) { streamed |= s == LinkState::Streaming; });
  openHost();
  // (Until two answers were refused, however long a loaded machine takes to send the Hellos.)
  ASSERT_TRUE(waitFor([&] { return host.stats().refused_acks >= 2; }, 10000))
      << host.stats().refused_acks;
  EXPECT_FALSE(streamed);
  EXPECT_NE(host.state(), LinkState::Streaming);
  // Each Hello of one open() carries the same non-zero nonce.
  raw.poll();
  std::vector<std::uint32_t> nonces;
  for (const Frame& f : raw.received)
    if (const auto* h = std::get_if<Hello>(&f.message)) nonces.push_back(h->nonce);
  ASSERT_GE(nonces.size(), 2u);
  EXPECT_NE(nonces[0], 0u);
  EXPECT_EQ(std::count(nonces.begin(), nonces.end(), nonces[0]), std::ptrdiff_t(nonces.size()));
}

TEST_F(LinkTest, ARobotOfAnotherIdentityOnThePathIsRefused) {
  robot_settings.firmware = "robot-a";
  robot_settings.robot_id = 1;
  makeRobot();
  QStringList refusals;
  QObject::connect(&host, &SerialLink::sessionRefused,
                   [&](const QString& why) { refusals << why; });
  openHost();
  ASSERT_TRUE(waitStreaming());
  // Unplugged; another robot (or another process's pty) appears behind the same path.
  robot.reset();
  pty->closeAll();
  link.unplug();
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Reconnecting; }, 5000));
  robot_settings.firmware = "robot-b";
  robot_settings.robot_id = 2;
  makeRobot();
  int applied = 0;
  QObject::connect(robot.get(), &RobotEndpoint::velocityApplied,
                   [&](const VelocityCommand&) { ++applied; });
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Refused; }, 5000))
      << SerialLink::stateName(host.state()).toStdString();
  ASSERT_EQ(refusals.size(), 1);
  EXPECT_TRUE(refusals[0].contains("\"robot-b\" #2") && refusals[0].contains("\"robot-a\" #1"))
      << refusals[0].toStdString();
  EXPECT_FALSE(host.sendVelocity(Command(0.1, 0, 0, 0), 9));
  runFor(200);
  EXPECT_EQ(host.state(), LinkState::Refused);  // until the operator opens the link again
  EXPECT_EQ(applied, 0);
  // Opening again accepts the robot that is there now.
  openHost();
  ASSERT_TRUE(waitStreaming());
  EXPECT_TRUE(host.sendVelocity(Command(0.1, 0, 0, 0), 10));
}

TEST_F(LinkTest, AStatePeriodTheWatchdogCannotWatchIsRefused) {
  settings.watchdog_timeout_ms = 500;
  settings.state_period_ms = 600;  // legal for the robot; the host would flap lost/streaming
  QStringList refusals;
  QObject::connect(&host, &SerialLink::sessionRefused,
                   [&](const QString& why) { refusals << why; });
  openHost();
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Refused; }, 5000));
  ASSERT_EQ(refusals.size(), 1);
  EXPECT_TRUE(refusals[0].contains("every 600 ms") && refusals[0].contains("every 166 ms"))
      << refusals[0].toStdString();
}

TEST_F(LinkTest, AnImplausibleStateIsRefusedAndStopsTheRobot) {
  openHost();
  ASSERT_TRUE(waitStreaming());
  QStringList refused;
  QObject::connect(&host, &SerialLink::stateRefused, [&](const QString& why) { refused << why; });
  std::vector<StopReason> stops;
  QObject::connect(robot.get(), &RobotEndpoint::motorsStopped,
                   [&](StopReason r, std::uint32_t) { stops.push_back(r); });
  ASSERT_TRUE(host.sendVelocity(Command(0.1, 0, 0, 0), 1));
  RobotState bad;
  bad.theta1 = 1e30f;
  bad.range_count = 2;
  robot->setMeasuredState(bad);
  ASSERT_TRUE(waitFor([&] { return !refused.isEmpty() && !stops.empty(); }, 3000));
  EXPECT_TRUE(refused[0].contains("theta1")) << refused[0].toStdString();
  EXPECT_EQ(stops[0], StopReason::StopCommand);
  EXPECT_NE(host.snapshot().robot->theta1, 1e30f);  // never believed
  // Refused States do not keep the link alive: with nothing but them, it is lost.
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Lost; }, 3000));
  EXPECT_GE(host.stats().refused_states, 5u);
  EXPECT_FALSE(host.sendVelocity(Command(0.1, 0, 0, 0), 2));
}

TEST_F(LinkTest, AForeignProtocolVersionIsReportedOnce) {
  robot.reset();
  RawRobot raw(*pty);
  raw.answer = false;
  QStringList errors;
  QObject::connect(&host, &SerialLink::errorReceived, [&](int code, const QString& text) {
    if (code == int(ErrorCode::UnsupportedVersion)) errors << text;
  });
  openHost();
  // A newer robot's State: a good frame but for its version byte.
  const std::uint8_t foreign = kProtocolVersion + 1;
  std::array<std::uint8_t, kMaxRawFrame> raw_frame{};
  const std::size_t n = encodeRaw(plausible(), 0, raw_frame);
  raw_frame[0] = foreign;
  const std::uint32_t crc = crc32c(std::span(raw_frame.data(), n - kCrcSize));
  for (int i = 0; i < 4; ++i) raw_frame[n - kCrcSize + i] = std::uint8_t(crc >> (8 * i));
  std::vector<std::uint8_t> wire(n + 2);
  wire.resize(cobsEncode(std::span(raw_frame.data(), n), wire));
  wire.push_back(0);
  for (int i = 0; i < 3; ++i) raw.sendBytes(wire);
  ASSERT_TRUE(waitFor([&] { return !errors.isEmpty(); }, 3000));
  runFor(100);
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(
      errors[0].contains(QString("protocol v%1, this host v%2").arg(foreign).arg(kProtocolVersion)))
      << errors[0].toStdString();
  EXPECT_EQ(host.stats().unknown, 3u);
}

// The link's own thread keeps the line's timing while the thread that commands it is blocked
// (a slow render, a stalled engine): heartbeats go on, and the host's idle stop comes on time.
TEST(LinkThread, TheLineKeepsItsTimingWhileTheCommandingThreadIsBlocked) {
  visgrasp::test::ensureApp();
  Pty pty;
  // The robot, in a thread of its own: it sees the bytes as they come.
  QThread robot_thread;
  robot_thread.start();
  auto* robot = new RobotEndpoint;
  robot->moveToThread(&robot_thread);
  std::mutex m;
  std::vector<qint64> arrivals;  // every frame received, steady clock
  std::vector<StopReason> stops;
  int applied = 0;
  QObject::connect(robot, &RobotEndpoint::velocityApplied, robot, [&](const VelocityCommand&) {
    std::lock_guard lock(m);
    ++applied;
  });
  QObject::connect(robot, &RobotEndpoint::motorsStopped, robot, [&](StopReason r, std::uint32_t) {
    std::lock_guard lock(m);
    stops.push_back(r);
  });
  QMetaObject::invokeMethod(
      robot, [&] { ASSERT_TRUE(robot->attachFd(pty.master(), false)); },
      Qt::BlockingQueuedConnection);

  QThread link_thread;
  link_thread.start();
  auto* host = new SerialLink;
  host->moveToThread(&link_thread);
  LinkSettings s;
  s.port = QString::fromStdString(pty.slavePath());
  QMetaObject::invokeMethod(host, [&] { host->open(s); });
  ASSERT_TRUE(waitFor(
      [&] { return host->snapshot().state == LinkState::Streaming && host->snapshot().robot; },
      5000));
  // Count frames at the robot from here on, by its decoder's counter, sampled in its thread.
  std::atomic<bool> sampling{true};
  std::thread sampler([&] {
    std::uint64_t last = 0;
    while (sampling.load()) {
      std::uint64_t frames = 0;
      QMetaObject::invokeMethod(
          robot, [&] { frames = robot->stats().rx.frames; }, Qt::BlockingQueuedConnection);
      if (frames != last) {
        std::lock_guard lock(m);
        arrivals.push_back(SerialLink::nowNs());
        last = frames;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  QMetaObject::invokeMethod(host, [&] { host->sendVelocity(Command(0.1, 0, 0, 0), 1); });
  // The commanding thread (this one) is blocked for 600 ms: nothing it could do would reach the
  // line; the link thread alone must keep it.
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  sampling.store(false);
  sampler.join();
  // Everything the robot saw, then the threads down, then the checks (an early return would
  // leave them running; the endpoint's close reports its stop through the lambdas above).
  std::vector<qint64> seen;
  std::vector<StopReason> stopped;
  int commands = 0;
  {
    std::lock_guard lock(m);
    seen = arrivals;
    stopped = stops;
    commands = applied;
  }
  QMetaObject::invokeMethod(host, [host] { delete host; }, Qt::BlockingQueuedConnection);
  QMetaObject::invokeMethod(robot, [robot] { delete robot; }, Qt::BlockingQueuedConnection);
  link_thread.quit();
  link_thread.wait();
  robot_thread.quit();
  robot_thread.wait();
  EXPECT_EQ(commands, 1);
  ASSERT_FALSE(stopped.empty());
  EXPECT_EQ(stopped[0], StopReason::StopCommand);  // the host's idle stop, not the robot's watchdog
  ASSERT_GE(seen.size(), 8u);
  qint64 largest = 0;
  for (std::size_t i = 1; i < seen.size(); ++i) largest = std::max(largest, seen[i] - seen[i - 1]);
  EXPECT_LT(largest, 100'000'000) << "largest gap " << largest / 1e6 << " ms";
}
