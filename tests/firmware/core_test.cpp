// The firmware core (firmware/src/vg_robot.c, C compiled as C) alone, on a host board whose clock
// the test advances: the session, the watchdog to the millisecond, the fault bits' clearing rules,
// saturation by the worst ratio, the gripper state machine, the E-stop hold (docs/protocol.md
// section 3 is the spec; RobotEndpoint's pty tests run the same rules through the wrapper).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core_board.h"

using namespace visgrasp::robot;
using visgrasp::test::CoreBoard;

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

std::uint16_t lastFaults(const CoreBoard& b) {
  const auto s = b.lastOf<RobotState>();
  EXPECT_TRUE(s.has_value());
  return s ? s->faults : 0xFFFF;
}
// The faults of the next State (the period is 20 ms).
std::uint16_t nextFaults(CoreBoard& b) {
  const std::size_t n = b.sentOf<RobotState>().size();
  for (int i = 0; i < 40 && b.sentOf<RobotState>().size() == n; ++i) b.run(1);
  return lastFaults(b);
}
}  // namespace

TEST(FirmwareCore, HelloOpensASessionWithClampedTimingAndTheRobotsIdentity) {
  CoreBoard b;
  b.init();
  EXPECT_EQ(b.drives, 1) << "init sets the motors to zero";
  EXPECT_EQ(b.wheels[0], 0.0f);
  b.send(Hello{10, 5000, 0xC0FFEE01u});
  const auto ack = b.lastOf<HelloAck>();
  ASSERT_TRUE(ack.has_value());
  EXPECT_EQ(ack->command_timeout_ms, 50);
  EXPECT_EQ(ack->state_period_ms, 1000);
  EXPECT_EQ(ack->nonce, 0xC0FFEE01u);
  EXPECT_EQ(ack->robot_id, 7u);
  EXPECT_EQ(ack->firmwareName(), "core-test");
  EXPECT_EQ(ack->range_sensors, 2);
  EXPECT_EQ(ack->capabilities, kCapArm | kCapGripper);
  const auto session = b.eventsOf(VG_EVENT_SESSION);
  ASSERT_EQ(session.size(), 1u);
  EXPECT_EQ(session[0].nonce, 0xC0FFEE01u);
  EXPECT_EQ(session[0].timeout_ms, 10);  // as requested
  b.send(Hello{0, 0, 1});
  EXPECT_EQ(b.lastOf<HelloAck>()->command_timeout_ms, 250);
  EXPECT_EQ(b.lastOf<HelloAck>()->state_period_ms, 20);
}

TEST(FirmwareCore, StatesComeEveryPeriodWithTheClockAndTheSensors) {
  CoreBoard b(1000);
  b.init();
  b.run(100);
  EXPECT_TRUE(b.sentOf<RobotState>().empty()) << "no session, no States";
  b.ticks[0] = 1234;
  b.ticks[1] = -56;
  b.theta[0] = 0.25f;
  b.ranges[0] = 0.75f;
  b.send(Hello{2000, 20, 1});
  b.run(19);
  EXPECT_TRUE(b.sentOf<RobotState>().empty());
  b.run(1);
  ASSERT_EQ(b.sentOf<RobotState>().size(), 1u) << "the first State one period after HelloAck";
  b.run(200);
  const auto states = b.sentOf<RobotState>();
  ASSERT_EQ(states.size(), 11u);
  for (std::size_t i = 0; i < states.size(); ++i) {
    // time_us: ms since init (at board time 1000) times 1000.
    EXPECT_EQ(states[i].time_us, (120u + 20u * i) * 1000u);
    EXPECT_EQ(states[i].left_ticks, 1234);
    EXPECT_EQ(states[i].right_ticks, -56);
    EXPECT_EQ(states[i].theta1, 0.25f);
    EXPECT_EQ(states[i].range_count, 2);
    EXPECT_EQ(states[i].ranges[0], 0.75f);
    EXPECT_EQ(states[i].gripper, GripperState::Open);  // as sensed, never commanded
  }
  // A main loop that stalls catches up with one State, not a burst.
  const std::size_t before = b.sentOf<RobotState>().size();
  b.ms += 100;
  b.poll();
  b.poll();
  EXPECT_EQ(b.sentOf<RobotState>().size(), before + 1);
}

TEST(FirmwareCore, WatchdogStopsAMovingRobotAfterTheTimeoutToTheMillisecond) {
  CoreBoard b;
  b.init();
  b.send(Hello{250, 20, 1});
  b.send(VelocityCommand{1, 0.2f, 0.1f, 0, 0});
  ASSERT_EQ(b.eventsOf(VG_EVENT_VELOCITY).size(), 1u);
  EXPECT_NE(b.wheels[0], 0.0f);
  b.run(250);
  EXPECT_TRUE(b.eventsOf(VG_EVENT_STOP).empty()) << "not yet: 250 ms is the timeout";
  b.run(1);
  const auto stops = b.eventsOf(VG_EVENT_STOP);
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0].reason, VG_STOP_WATCHDOG);
  EXPECT_EQ(stops[0].seq, 1u);
  EXPECT_EQ(b.wheels[0], 0.0f);
  EXPECT_EQ(b.wheels[1], 0.0f);
  EXPECT_EQ(b.robot.counters.watchdog_stops, 1u);
  const auto errors = b.sentOf<ErrorMessage>();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].code, ErrorCode::CommandTimeout);
  EXPECT_EQ(nextFaults(b), kFaultCommandTimeout);
  b.run(1000);
  EXPECT_EQ(b.sentOf<ErrorMessage>().size(), 1u) << "said once";
  // Heartbeats keep the watchdog fed while they come, and clear nothing.
  b.send(VelocityCommand{2, 0.1f, 0, 0, 0});
  EXPECT_EQ(nextFaults(b), 0);
  for (int i = 0; i < 20; ++i) {
    b.run(50);
    b.send(Heartbeat{});
  }
  EXPECT_EQ(b.eventsOf(VG_EVENT_STOP).size(), 1u);
  b.run(251);
  EXPECT_EQ(b.eventsOf(VG_EVENT_STOP).size(), 2u);
}

TEST(FirmwareCore, WatchdogWorksAcrossTheClockWrap) {
  CoreBoard b(0xFFFFFF00u);  // 256 ms before the ms clock wraps
  b.init();
  b.send(Hello{250, 20, 1});
  b.send(VelocityCommand{1, 0.2f, 0, 0, 0});
  b.run(250);
  EXPECT_TRUE(b.eventsOf(VG_EVENT_STOP).empty());
  b.run(1);
  ASSERT_EQ(b.eventsOf(VG_EVENT_STOP).size(), 1u);
  EXPECT_EQ(b.sentOf<RobotState>().size(), 12u) << "one State every 20 ms across the wrap";
}

TEST(FirmwareCore, IdleWatchdogSetsTheFaultButSaysNothing) {
  CoreBoard b;
  b.init();
  b.send(Hello{250, 20, 1});
  b.run(300);
  EXPECT_EQ(lastFaults(b), kFaultCommandTimeout);
  EXPECT_TRUE(b.sentOf<ErrorMessage>().empty());
  EXPECT_TRUE(b.eventsOf(VG_EVENT_STOP).empty());
  EXPECT_EQ(b.robot.counters.watchdog_stops, 0u);
}

// docs/protocol.md section 3, rule 5, step by step.
TEST(FirmwareCore, FaultBitsClearAsDocumented) {
  CoreBoard b;
  b.init();
  b.send(Hello{500, 10, 1});
  b.send(VelocityCommand{1, 0.2f, 0, 0, 0});
  b.send(Hello{500, 10, 1});  // a Hello stops a moving robot
  ASSERT_EQ(b.eventsOf(VG_EVENT_STOP).size(), 1u);
  EXPECT_EQ(b.eventsOf(VG_EVENT_STOP)[0].reason, VG_STOP_NEW_SESSION);
  b.run(501);
  EXPECT_EQ(nextFaults(b), kFaultCommandTimeout);
  b.send(VelocityCommand{2, kInf, 0, 0, 0});
  EXPECT_EQ(nextFaults(b), kFaultCommandTimeout | kFaultInvalidCommand);
  b.send(Heartbeat{});
  EXPECT_EQ(nextFaults(b), kFaultCommandTimeout | kFaultInvalidCommand);
  b.send(StopCommand{3});
  EXPECT_EQ(nextFaults(b), kFaultCommandTimeout);
  b.send(VelocityCommand{4, kInf, 0, 0, 0});
  b.send(GripperCommand{5, GripperAction::Close});
  EXPECT_EQ(nextFaults(b), kFaultCommandTimeout);
  b.send(VelocityCommand{6, 0, 0, 0, 0});
  EXPECT_EQ(nextFaults(b), 0);
  b.run(501);
  b.send(VelocityCommand{7, 0, std::nanf(""), 0, 0});
  EXPECT_EQ(nextFaults(b), kFaultCommandTimeout | kFaultInvalidCommand);
  EXPECT_EQ(b.lastOf<RobotState>()->last_command_seq, 6u) << "a rejected command is not applied";
  b.send(Hello{500, 10, 2});
  EXPECT_EQ(nextFaults(b), 0);
  // Hardware bits are levels: in every State while the board reports them, reserved bits never.
  b.faults = kFaultMotor | kFaultLowBattery | 0x0100;
  EXPECT_EQ(nextFaults(b), kFaultMotor | kFaultLowBattery);
  b.faults = 0;
  EXPECT_EQ(nextFaults(b), 0);
}

TEST(FirmwareCore, CommandsWithoutASessionAreRefusedButStopIsObeyed) {
  CoreBoard b;
  b.init();
  b.send(VelocityCommand{7, 0.3f, 0, 0, 0});
  b.send(GripperCommand{8, GripperAction::Close});
  const auto errors = b.sentOf<ErrorMessage>();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].code, ErrorCode::NotReady);
  EXPECT_EQ(errors[0].text(), "no session: send Hello first");
  EXPECT_TRUE(b.eventsOf(VG_EVENT_VELOCITY).empty());
  EXPECT_EQ(b.gripper_drives, 0);
  b.send(StopCommand{9});
  ASSERT_EQ(b.eventsOf(VG_EVENT_STOP).size(), 1u);
  EXPECT_EQ(b.robot.last_command_seq, 9u);
  b.run(1000);
  EXPECT_TRUE(b.sentOf<RobotState>().empty());
}

TEST(FirmwareCore, AForeignVersionIsAnsweredWhatThisRobotSpeaks) {
  CoreBoard b;
  b.init();
  std::vector<std::uint8_t> raw = {1, 0x01, 0, 0, 0xFA, 0, 0x14, 0};  // a v1 Hello
  const std::uint32_t crc = crc32c(raw);
  for (int i = 0; i < 4; ++i) raw.push_back(std::uint8_t(crc >> (8 * i)));
  std::vector<std::uint8_t> wire(raw.size() + 2);
  wire.resize(cobsEncode(raw, wire));
  wire.push_back(0);
  b.rx.insert(b.rx.end(), wire.begin(), wire.end());
  b.poll();
  const auto errors = b.sentOf<ErrorMessage>();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].code, ErrorCode::UnsupportedVersion);
  EXPECT_EQ(errors[0].text(), "this robot speaks protocol v2");
  EXPECT_EQ(b.robot.session, 0);
  EXPECT_EQ(b.robot.counters.bad_version, 1u);
}

// Rule 4: r = max(1, max_i |u_i| / m_i), the robot applies u / r; the wheels get
// (v +- w b / 2) / radius.
TEST(FirmwareCore, SaturationScalesTheWholeCommandByTheWorstRatio) {
  CoreBoard b;
  b.config.limits[0] = 0.3f;
  b.config.limits[1] = 1.0f;
  b.config.limits[2] = 0.8f;
  b.config.limits[3] = 0.0f;  // no limit on the elbow
  b.init();
  b.send(Hello{250, 20, 1});
  b.send(VelocityCommand{1, 0.6f, -0.5f, 0.4f, 5.0f});  // v twice its limit: r = 2
  auto e = b.eventsOf(VG_EVENT_VELOCITY).back();
  EXPECT_FLOAT_EQ(e.u[0], 0.3f);
  EXPECT_FLOAT_EQ(e.u[1], -0.25f);
  EXPECT_FLOAT_EQ(e.u[2], 0.2f);
  EXPECT_FLOAT_EQ(e.u[3], 2.5f);
  EXPECT_FLOAT_EQ(b.wheels[0], (0.3f - 0.25f * 0.2f) / 0.075f);
  EXPECT_FLOAT_EQ(b.wheels[1], (0.3f + 0.25f * 0.2f) / 0.075f);
  EXPECT_FLOAT_EQ(b.joints[0], 0.2f);
  EXPECT_FLOAT_EQ(b.joints[1], 2.5f);
  // The worst axis decides: here the shoulder at 3x.
  b.send(VelocityCommand{2, -0.15f, 0.9f, -2.4f, 0});
  e = b.eventsOf(VG_EVENT_VELOCITY).back();
  EXPECT_FLOAT_EQ(e.u[0], -0.05f);
  EXPECT_FLOAT_EQ(e.u[1], 0.3f);
  EXPECT_FLOAT_EQ(e.u[2], -0.8f);
  // Within the limits: untouched, bit for bit.
  b.send(VelocityCommand{3, 0.1f, -0.05f, 0.2f, -0.1f});
  e = b.eventsOf(VG_EVENT_VELOCITY).back();
  EXPECT_EQ(e.u[0], 0.1f);
  EXPECT_EQ(e.u[1], -0.05f);
  EXPECT_EQ(e.u[2], 0.2f);
  EXPECT_EQ(e.u[3], -0.1f);
  // Positive w: the left wheel runs faster.
  EXPECT_LT(b.wheels[0], b.wheels[1]) << "w < 0: the right wheel runs faster";
  b.send(VelocityCommand{4, 0, 0.5f, 0, 0});
  EXPECT_GT(b.wheels[0], 0.0f);
  EXPECT_LT(b.wheels[1], 0.0f);
}

TEST(FirmwareCore, GripperReportsMovingUntilItGetsThereAndFaultsWhenItDoesNot) {
  CoreBoard b;
  b.config.gripper_timeout_ms = 1500;
  b.init();
  b.send(Hello{2000, 20, 1});
  b.run(20);
  EXPECT_EQ(b.lastOf<RobotState>()->gripper, GripperState::Open);
  b.send(GripperCommand{1, GripperAction::Close});
  EXPECT_EQ(b.gripper, 1);
  b.run(20);
  EXPECT_EQ(b.lastOf<RobotState>()->gripper, GripperState::Moving) << "still sensed open";
  b.sense = VG_SENSE_MOVING;
  b.send(GripperCommand{2, GripperAction::Close});  // the host repeats it: changes nothing
  EXPECT_EQ(b.gripper_drives, 1);
  EXPECT_EQ(b.eventsOf(VG_EVENT_GRIPPER).size(), 2u);
  b.run(20);
  EXPECT_EQ(b.lastOf<RobotState>()->gripper, GripperState::Moving);
  b.sense = VG_SENSE_STALLED;  // stopped on the can
  b.run(20);
  EXPECT_EQ(b.lastOf<RobotState>()->gripper, GripperState::Holding);
  EXPECT_EQ(b.lastOf<RobotState>()->faults, 0);
  // Opening, but the jaws never reach the open end: GRIPPER after the timeout, while it lasts.
  b.send(GripperCommand{3, GripperAction::Open});
  EXPECT_EQ(b.gripper, 0);
  b.sense = VG_SENSE_MOVING;
  b.run(1500);
  EXPECT_EQ(b.lastOf<RobotState>()->gripper, GripperState::Moving);
  EXPECT_EQ(b.lastOf<RobotState>()->faults, 0);
  b.send(Heartbeat{});
  b.run(20);
  EXPECT_EQ(b.lastOf<RobotState>()->faults, kFaultGripper);
  EXPECT_EQ(b.lastOf<RobotState>()->gripper, GripperState::Unknown);
  b.sense = VG_SENSE_OPEN;
  b.run(20);
  EXPECT_EQ(b.lastOf<RobotState>()->faults, 0);
  EXPECT_EQ(b.lastOf<RobotState>()->gripper, GripperState::Open);
  // An unknown action: rejected, the gripper not driven.
  b.send(GripperCommand{4, GripperAction(7)});
  EXPECT_EQ(b.gripper_drives, 2);
  EXPECT_EQ(b.sentOf<ErrorMessage>().back().code, ErrorCode::InvalidCommand);
}

TEST(FirmwareCore, EstopHoldsTheMotorsAndNothingResumesWhenItIsReleased) {
  CoreBoard b;
  b.init();
  b.send(Hello{2000, 20, 1});
  b.send(VelocityCommand{1, 0.2f, 0, 0.1f, 0});
  ASSERT_NE(b.wheels[0], 0.0f);
  b.estop = 1;
  b.poll();
  EXPECT_EQ(b.wheels[0], 0.0f);
  EXPECT_EQ(b.joints[0], 0.0f);
  EXPECT_EQ(nextFaults(b), kFaultEstop);
  b.send(VelocityCommand{2, 0.2f, 0, 0, 0});  // accepted, not driven
  EXPECT_EQ(b.robot.last_command_seq, 2u);
  EXPECT_EQ(b.wheels[0], 0.0f);
  b.estop = 0;
  b.run(100);
  EXPECT_EQ(b.wheels[0], 0.0f) << "released: still stopped";
  EXPECT_EQ(lastFaults(b), 0);
  b.send(VelocityCommand{3, 0.2f, 0, 0, 0});
  EXPECT_GT(b.wheels[0], 0.0f) << "the next command moves it";
}

TEST(FirmwareCore, DueTimeIsTheNextStateOrTheWatchdog) {
  CoreBoard b;
  b.init();
  EXPECT_EQ(vg_robot_due_ms(&b.robot), UINT32_MAX) << "no session: nothing timed";
  b.send(Hello{60, 20, 1});
  EXPECT_EQ(vg_robot_due_ms(&b.robot), 20u);
  b.run(15);
  EXPECT_EQ(vg_robot_due_ms(&b.robot), 5u);
  b.run(40);  // states at 20, 40; the watchdog at 61
  EXPECT_EQ(vg_robot_due_ms(&b.robot), 5u);
  b.run(5);
  EXPECT_EQ(vg_robot_due_ms(&b.robot), 1u) << "the watchdog fires after 60 ms, at 61";
}

TEST(FirmwareCore, RestartRestartsTheClockAndForgetsTheLastCommand) {
  CoreBoard b;
  b.init();
  b.send(Hello{2000, 20, 1});
  b.send(GripperCommand{5, GripperAction::Close});
  b.run(500);
  vg_robot_restart(&b.robot);
  b.run(20);
  const auto s = b.lastOf<RobotState>();
  EXPECT_EQ(s->time_us, 20000u);
  EXPECT_EQ(s->last_command_seq, 0u);
  EXPECT_EQ(s->gripper, GripperState::Open) << "as sensed: no command since the restart";
  EXPECT_EQ(b.robot.session, 1);
  vg_robot_end_session(&b.robot);
  const std::size_t n = b.sent.size();
  b.run(100);
  EXPECT_EQ(b.sent.size(), n) << "no session, no States";
}
