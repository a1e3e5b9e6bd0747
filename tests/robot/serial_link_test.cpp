// SerialLink (host) against RobotEndpoint (robot) over real ptys: handshake, commands with their
// sequence, watchdogs on both sides, loss and reconnection, the bounded queue (issue 6).
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <algorithm>
#include <cmath>
#include <memory>

#include "robot/robot_endpoint.h"
#include "robot/serial_link.h"
#include "robot_fixture.h"

using namespace visgrasp::robot;
using visgrasp::Command;
using visgrasp::test::Pty;
using visgrasp::test::runFor;
using visgrasp::test::waitFor;

TEST_F(LinkTest, HandshakeReachesStreaming) {
  std::vector<QString> names;
  std::vector<HelloAck> hellos;
  std::vector<QString> traffic;
  std::vector<LinkStats> stats;
  QObject::connect(&host, &SerialLink::statsChanged,
                   [&](const LinkStats& s) { stats.push_back(s); });
  QObject::connect(&host, &SerialLink::linkStateChanged,
                   [&](LinkState, const QString& name) { names.push_back(name); });
  QObject::connect(&host, &SerialLink::helloReceived,
                   [&](const HelloAck& a) { hellos.push_back(a); });
  QObject::connect(&host, &SerialLink::trafficLine,
                   [&](const QString& line) { traffic.push_back(line); });
  openHost();
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Streaming; }, 5000))
      << "state " << SerialLink::stateName(host.state()).toStdString();
  EXPECT_EQ(names, (std::vector<QString>{"opening", "handshaking", "streaming"}));
  ASSERT_EQ(hellos.size(), 1u);
  EXPECT_EQ(hellos[0].capabilities, kCapArm | kCapGripper);
  EXPECT_EQ(hellos[0].range_sensors, 2);
  EXPECT_EQ(hellos[0].command_timeout_ms, 250);  // as asked for by the host
  EXPECT_EQ(hellos[0].firmwareName(), "test-robot");
  EXPECT_TRUE(robot->sessionOpen());
  EXPECT_EQ(robot->statePeriodMs(), settings.state_period_ms);

  // States stream; the snapshot follows them.
  int states = 0;
  QObject::connect(&host, &SerialLink::stateReceived, [&](const RobotState&) { ++states; });
  RobotState measured;
  measured.theta1 = 0.25f;
  measured.left_ticks = 1234;
  measured.range_count = 2;
  measured.ranges = {0.5f, 0.75f};
  robot->setMeasuredState(measured);
  ASSERT_TRUE(waitFor([&] { return states >= 5; }, 5000));
  const LinkSnapshot snap = host.snapshot();
  EXPECT_EQ(snap.state, LinkState::Streaming);
  ASSERT_TRUE(snap.hello && snap.robot);
  EXPECT_EQ(snap.robot->theta1, 0.25f);
  EXPECT_EQ(snap.robot->left_ticks, 1234);
  EXPECT_EQ(snap.robot->range_count, 2);
  EXPECT_EQ(snap.robot->ranges[1], 0.75f);
  EXPECT_LT(SerialLink::nowNs() - snap.robot_state_received_ns, 2'000'000'000);

  // The traffic monitor saw the frames both ways, one line each.
  auto seen = [&](const QString& prefix) {
    return std::any_of(traffic.begin(), traffic.end(),
                       [&](const QString& l) { return l.startsWith(prefix); });
  };
  EXPECT_TRUE(seen("TX HELLO #"));
  EXPECT_TRUE(seen("RX HELLO_ACK #"));
  EXPECT_TRUE(seen("RX STATE #"));
  EXPECT_EQ(host.stats().crc_errors, 0u);
  // Statistics are published, coalesced (at most every 100 ms), and they grow.
  ASSERT_TRUE(waitFor([&] { return stats.size() >= 2; }, 5000));
  EXPECT_GT(stats.back().frames_received, stats.front().frames_received);
  EXPECT_GT(stats.back().bytes_received, 0u);
  EXPECT_GE(stats.back().frames_sent, 1u);
  EXPECT_LE(stats.size(), std::size_t(states));  // fewer updates than frames
}

TEST_F(LinkTest, VelocityCommandsArriveWithTheirSequence) {
  openHost();
  ASSERT_TRUE(waitStreaming());
  std::vector<VelocityCommand> applied;
  QObject::connect(robot.get(), &RobotEndpoint::velocityApplied,
                   [&](const VelocityCommand& u) { applied.push_back(u); });
  constexpr int kCount = 30;
  for (int i = 0; i < kCount; ++i) {
    const Command u(0.01 * i, -0.02 * i, 0.5, -0.25 - 0.001 * i);
    ASSERT_TRUE(host.sendVelocity(u, std::uint32_t(1000 + i)));
    // At the control rate: the next command only once this one is out (like a real tick).
    waitFor([&] { return int(applied.size()) > i; }, 5000);
  }
  ASSERT_EQ(applied.size(), std::size_t(kCount));
  for (int i = 0; i < kCount; ++i) {
    EXPECT_EQ(applied[i].seq, std::uint32_t(1000 + i));
    EXPECT_EQ(applied[i].v, float(0.01 * i));
    EXPECT_EQ(applied[i].w, float(-0.02 * i));
    EXPECT_EQ(applied[i].dtheta1, 0.5f);
    EXPECT_EQ(applied[i].dtheta2, float(-0.25 - 0.001 * i));
  }
  // The robot reports the last sequence applied back in its state.
  ASSERT_TRUE(waitFor(
      [&] {
        const auto s = host.snapshot();
        return s.robot && s.robot->last_command_seq == 1000 + kCount - 1;
      },
      5000));
  EXPECT_EQ(host.stats().dropped, 0u);
  EXPECT_GE(host.stats().frames_sent, std::uint64_t(kCount) + 1);

  // A non-finite command never reaches the robot: the link sends Stop instead.
  std::vector<StopReason> stops;
  QObject::connect(robot.get(), &RobotEndpoint::motorsStopped,
                   [&](StopReason r, std::uint32_t) { stops.push_back(r); });
  EXPECT_FALSE(host.sendVelocity(Command(NAN, 0, 0, 0), 2000));
  ASSERT_TRUE(waitFor([&] { return !stops.empty(); }, 5000));
  EXPECT_EQ(stops[0], StopReason::StopCommand);
  EXPECT_EQ(robot->lastCommandSeq(), 2000u);
  EXPECT_EQ(applied.size(), std::size_t(kCount));
}

TEST_F(LinkTest, GripperCommandsArrive) {
  openHost();
  ASSERT_TRUE(waitStreaming());
  std::vector<std::pair<GripperAction, std::uint32_t>> got;
  QObject::connect(robot.get(), &RobotEndpoint::gripperCommanded,
                   [&](GripperAction a, std::uint32_t seq) { got.emplace_back(a, seq); });
  ASSERT_TRUE(host.sendGripper(GripperAction::Close, 11));
  ASSERT_TRUE(host.sendGripper(GripperAction::Open, 12));
  ASSERT_TRUE(waitFor([&] { return got.size() == 2; }, 5000));
  EXPECT_EQ(got[0], std::make_pair(GripperAction::Close, 11u));
  EXPECT_EQ(got[1], std::make_pair(GripperAction::Open, 12u));
}

TEST_F(LinkTest, HostStopsTheRobotWhenTheEngineStopsCommanding) {
  openHost();
  ASSERT_TRUE(waitStreaming());
  std::vector<StopReason> stops;
  QElapsedTimer since_last;
  QObject::connect(robot.get(), &RobotEndpoint::motorsStopped,
                   [&](StopReason r, std::uint32_t) { stops.push_back(r); });
  int applied = 0;
  QObject::connect(robot.get(), &RobotEndpoint::velocityApplied,
                   [&](const VelocityCommand&) { ++applied; });
  ASSERT_TRUE(host.sendVelocity(Command(0.2, 0, 0, 0), 1));
  ASSERT_TRUE(waitFor([&] { return applied == 1; }, 5000));
  since_last.start();
  ASSERT_TRUE(waitFor([&] { return !stops.empty(); }, 5000));
  EXPECT_EQ(stops[0], StopReason::StopCommand);  // the host's idle stop, not the robot watchdog
  EXPECT_GE(since_last.elapsed(), settings.robot_command_timeout_ms - 30);
  // Heartbeats keep the session alive: no watchdog stop and still streaming afterwards.
  runFor(3 * settings.robot_command_timeout_ms);
  EXPECT_EQ(robot->stats().watchdog_stops, 0u);
  EXPECT_EQ(stops.size(), 1u);
  EXPECT_EQ(host.state(), LinkState::Streaming);
}

TEST_F(LinkTest, ReportsLostWhenTheRobotGoesSilentAndRecovers) {
  openHost();
  ASSERT_TRUE(waitStreaming());
  QElapsedTimer silent;
  robot->setSilent(true);
  silent.start();
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Lost; }, 10000));
  EXPECT_GE(silent.elapsed(), settings.watchdog_timeout_ms - 30);
  // Not long after it either (generous: the event loop shares 2 loaded cores with the suite).
  EXPECT_LT(silent.elapsed(), 3 * settings.watchdog_timeout_ms + 1000);
  EXPECT_FALSE(host.sendVelocity(Command(0.1, 0, 0, 0), 5));  // no commands into the void
  robot->setSilent(false);
  ASSERT_TRUE(waitStreaming(10000));
  EXPECT_TRUE(host.sendVelocity(Command(0.1, 0, 0, 0), 6));
}

TEST_F(LinkTest, ReconnectsWhenThePortDisappearsAndComesBack) {
  std::vector<LinkState> states;
  QObject::connect(&host, &SerialLink::linkStateChanged,
                   [&](LinkState s, const QString&) { states.push_back(s); });
  openHost();
  ASSERT_TRUE(waitStreaming());

  // Unplug: the robot side goes away and the pty with it.
  robot.reset();
  pty->closeAll();
  link.unplug();
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Reconnecting; }, 10000))
      << SerialLink::stateName(host.state()).toStdString();
  runFor(3 * settings.reconnect_interval_ms);  // retries fail while nothing is there
  EXPECT_EQ(host.state(), LinkState::Reconnecting);

  // Plug in again: a new pty (new /dev/pts/N) behind the same path.
  makeRobot();
  std::vector<VelocityCommand> applied;
  QObject::connect(robot.get(), &RobotEndpoint::velocityApplied,
                   [&](const VelocityCommand& u) { applied.push_back(u); });
  ASSERT_TRUE(waitStreaming(10000)) << SerialLink::stateName(host.state()).toStdString();
  EXPECT_GE(host.stats().reconnects, 1u);
  ASSERT_TRUE(host.sendVelocity(Command(0.05, 0, 0, 0), 77));
  ASSERT_TRUE(waitFor([&] { return !applied.empty(); }, 5000));
  EXPECT_EQ(applied[0].seq, 77u);
  // Streaming, then (after the unplug) reconnecting, and streaming again at the end. (By order,
  // not index: on a loaded machine a stalled event loop may let the watchdog report a Lost in
  // between, which is right.)
  const auto up = std::find(states.begin(), states.end(), LinkState::Streaming);
  ASSERT_NE(up, states.end());
  EXPECT_NE(std::find(up, states.end(), LinkState::Reconnecting), states.end());
  EXPECT_EQ(states.back(), LinkState::Streaming);
}

TEST_F(LinkTest, RobotClosingAfterSomeSecondsIsARecoverableLoss) {
  settings.watchdog_timeout_ms = 200;
  robot_settings.faults.close_after_s = 0.3;
  makeRobot();
  openHost();
  ASSERT_TRUE(waitStreaming());
  bool closed = false;
  QObject::connect(robot.get(), &RobotEndpoint::transportClosed, [&] { closed = true; });
  ASSERT_TRUE(waitFor([&] { return closed; }, 5000));
  ASSERT_TRUE(waitFor([&] { return host.state() != LinkState::Streaming; }, 5000));
  // The same pty comes back to life (the robot re-opens it): the host finds it again.
  robot_settings.faults.close_after_s = 0;
  robot->setFaults(robot_settings.faults);
  ASSERT_TRUE(robot->attachFd(pty->master(), false));
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Streaming; }, 10000));
}

TEST_F(LinkTest, SurvivesCorruptedDroppedAndDelayedFrames) {
  robot_settings.faults.tx_corrupt = 0.15;
  robot_settings.faults.tx_drop = 0.1;
  robot_settings.faults.tx_delay = 0.1;
  robot_settings.faults.delay_ms = 15;
  robot_settings.faults.seed = 42;
  settings.state_period_ms = 10;
  makeRobot();
  openHost();
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Streaming; }, 10000));
  std::vector<std::uint32_t> times;
  QObject::connect(&host, &SerialLink::stateReceived,
                   [&](const RobotState& s) { times.push_back(s.time_us); });
  ASSERT_TRUE(waitFor([&] { return robot->stats().corrupted >= 20; }, 10000));
  robot->setSilent(true);  // stop the flow, then compare the counts once everything arrived
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Lost; }, 10000));
  const LinkStats s = host.stats();
  const EndpointStats& r = robot->stats();
  // Each corrupted frame is counted once (twice if the flipped bit made a 0x00 and split it).
  EXPECT_GE(s.resyncs, r.corrupted);
  EXPECT_LE(s.resyncs, 2 * r.corrupted);
  EXPECT_EQ(s.resyncs, s.crc_errors + s.malformed + s.oversize + s.unknown);
  EXPECT_GT(s.rx_seq_gaps, 0u);
  EXPECT_LE(s.rx_seq_gaps, r.dropped + r.corrupted + r.delayed);
  EXPECT_GT(s.rx_out_of_order, 0u);  // delayed frames arrived late
  // States given to the engine never go back in time, although frames were reordered.
  ASSERT_GT(times.size(), 20u);
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GT(times[i], times[i - 1]);
}

TEST_F(LinkTest, QueueDropsOldestVelocitiesAndStopJumpsIt) {
  settings.watchdog_timeout_ms = 10000;  // the robot stops reading; the link must not care
  settings.queue_length = 8;
  openHost();
  ASSERT_TRUE(waitStreaming());
  robot->close();  // nobody reads the pty now; the host keeps its port open
  Pty::drainDiscard(pty->master());

  // No event loop between these calls: the port cannot write, so the queue overflows.
  constexpr std::uint32_t kCount = 100;
  for (std::uint32_t i = 0; i < kCount; ++i)
    ASSERT_TRUE(host.sendVelocity(Command(0.1, 0, 0, 0), i));
  const quint64 dropped_before_stop = host.stats().dropped;
  EXPECT_GT(dropped_before_stop, 0u);
  ASSERT_TRUE(host.sendStop(5000));
  EXPECT_GT(host.stats().dropped, dropped_before_stop);  // queued velocities went with the stop
  ASSERT_TRUE(host.sendVelocity(Command(0.2, 0, 0, 0), 6000));  // after the stop: kept

  // What reaches the wire: the few commands the port had taken, Stop, then the new command.
  Decoder d;
  std::vector<Frame> frames;
  ASSERT_TRUE(waitFor(
      [&] {
        Pty::drain(pty->master(), d, [&](const Frame& f) {
          if (typeOf(f.message) != MessageType::Heartbeat) frames.push_back(f);
        });
        return !frames.empty() && std::holds_alternative<VelocityCommand>(frames.back().message) &&
               std::get<VelocityCommand>(frames.back().message).seq == 6000;
      },
      5000));
  std::vector<std::uint32_t> before_stop;
  std::size_t stop_at = frames.size();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (const auto* v = std::get_if<VelocityCommand>(&frames[i].message); v && i < stop_at) {
      before_stop.push_back(v->seq);
    }
    if (std::holds_alternative<StopCommand>(frames[i].message)) stop_at = std::min(stop_at, i);
  }
  ASSERT_LT(stop_at, frames.size());
  EXPECT_EQ(std::get<StopCommand>(frames[stop_at].message).seq, 5000u);
  EXPECT_EQ(frames.size(), stop_at + 2);  // Stop, then only the command sent after it
  // Velocities before the stop are the first ones, in order, and few (bounded by the port).
  ASSERT_FALSE(before_stop.empty());
  for (std::size_t i = 0; i < before_stop.size(); ++i) EXPECT_EQ(before_stop[i], i);
  EXPECT_LE(before_stop.size(), 8u);
  EXPECT_EQ(host.stats().dropped, kCount - before_stop.size());
  EXPECT_EQ(d.stats().errors(), 0u);
}

TEST_F(LinkTest, QueueKeepsTheNewestVelocitiesWhenFull) {
  settings.watchdog_timeout_ms = 10000;
  settings.queue_length = 5;
  openHost();
  ASSERT_TRUE(waitStreaming());
  robot->close();
  Pty::drainDiscard(pty->master());
  constexpr std::uint32_t kCount = 50;
  for (std::uint32_t i = 0; i < kCount; ++i)
    ASSERT_TRUE(host.sendVelocity(Command(0.1, 0, 0, 0), i));
  Decoder d;
  std::vector<std::uint32_t> seqs;
  ASSERT_TRUE(waitFor(
      [&] {
        Pty::drain(pty->master(), d, [&](const Frame& f) {
          if (const auto* v = std::get_if<VelocityCommand>(&f.message)) seqs.push_back(v->seq);
        });
        return !seqs.empty() && seqs.back() == kCount - 1;
      },
      5000));
  // The first few (already in the port), then exactly the newest queue_length ones.
  ASSERT_GE(seqs.size(), 6u);
  const std::vector<std::uint32_t> tail(seqs.end() - 5, seqs.end());
  EXPECT_EQ(tail, (std::vector<std::uint32_t>{45, 46, 47, 48, 49}));
  for (std::size_t i = 0; i + 5 < seqs.size(); ++i) EXPECT_EQ(seqs[i], i);
  EXPECT_EQ(host.stats().dropped, kCount - seqs.size());
}

TEST(SerialLink, OpenFailureRetriesWithoutBlockingUntilTheDeviceAppears) {
  visgrasp::test::ensureApp();
  visgrasp::test::PtyLink path;  // nothing there yet
  SerialLink host;
  LinkSettings s;
  s.port = path.qpath();
  s.reconnect_interval_ms = 50;
  std::vector<QString> errors;
  QObject::connect(&host, &SerialLink::portError, [&](const QString& e) { errors.push_back(e); });
  host.open(s);
  // open() returned without the device and without an event loop having run: it tried once,
  // said so once, and left the retries to its timer (a blocking open would never return here).
  EXPECT_EQ(host.state(), LinkState::Reconnecting);
  EXPECT_EQ(errors.size(), 1u);
  runFor(300);  // several retries, one message
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(errors[0].contains(path.qpath())) << errors[0].toStdString();
  EXPECT_EQ(host.state(), LinkState::Reconnecting);
  // The device appears: the next retry opens it.
  Pty pty;
  path.pointTo(pty);
  RobotEndpoint robot;
  ASSERT_TRUE(robot.attachFd(pty.master(), false));
  ASSERT_TRUE(waitFor([&] { return host.state() == LinkState::Streaming; }, 5000));
  QObject::disconnect(&host, nullptr, nullptr, nullptr);
  host.close();
  EXPECT_EQ(host.state(), LinkState::Closed);
  EXPECT_EQ(SerialLink::stateName(LinkState::Reconnecting), "reconnecting");
}

TEST(SerialLink, SettingsComeFromTheLinkParameters) {
  visgrasp::ParamSet p;
  p.set("link.baud", 57600);
  p.set("link.watchdog_timeout", 0.3);
  p.set("link.parity", 1);
  p.setFromText("link.stop_bits", "two", "test");
  p.setFromText("link.flow_control", "hardware", "test");
  const LinkSettings s = LinkSettings::fromParams(p, "ttyUSB0");
  EXPECT_EQ(s.port, "ttyUSB0");
  EXPECT_EQ(s.baud, 57600);
  EXPECT_EQ(s.parity, QSerialPort::EvenParity);
  EXPECT_EQ(s.stop_bits, QSerialPort::TwoStop);
  EXPECT_EQ(s.flow_control, QSerialPort::HardwareControl);
  EXPECT_EQ(s.watchdog_timeout_ms, 300);
  EXPECT_EQ(s.robot_command_timeout_ms, 250);
  EXPECT_EQ(s.heartbeat_period_ms, 50);
  EXPECT_EQ(s.queue_length, 8);
}
