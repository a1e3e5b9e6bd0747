// SerialRobot's picture of the robot over a real pty (issue 14): odometry and clock re-based on a
// new session (a robot that rebooted counts from zero), never corrupted by a refused State, and
// each fault bit turned into the engine's reaction (hold, e-stop, a message).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../robot/pty_fixture.h"
#include "robot/robot_endpoint.h"
#include "runtime/serial_robot.h"

namespace visgrasp {
namespace {

using test::waitFor;

class SerialRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::ensureApp();
    makeRobot();
    params_.set("link.watchdog_timeout", 0.3);
    params_.set("link.reconnect_interval", 0.1);
    serial_ = std::make_unique<SerialRobot>(link_.qpath(), params_);
    QObject::connect(serial_.get(), &Robot::holdRequested,
                     [this](const QString& why) { holds_ << why; });
    QObject::connect(serial_.get(), &Robot::estopRequested,
                     [this](const QString& why) { estops_ << why; });
    QObject::connect(serial_.get(), &Robot::problem,
                     [this](const QString& why) { problems_ << why; });
    QString error;
    ASSERT_TRUE(serial_->start(&error));
  }
  void TearDown() override { serial_.reset(); }
  // A robot switched on: a new pty behind the path, its counters and clock at zero.
  void makeRobot() {
    robot_.reset();
    pty_ = std::make_unique<test::Pty>();
    link_.pointTo(*pty_);
    robot_ = std::make_unique<robot::RobotEndpoint>();
    ASSERT_TRUE(robot_->attachFd(pty_->master(), false));
  }
  void measure(std::int32_t left, std::int32_t right, std::uint16_t faults = 0) {
    robot::RobotState s;
    s.left_ticks = left;
    s.right_ticks = right;
    s.faults = faults;
    s.range_count = 2;
    robot_->setMeasuredState(s);
  }
  // Waits until the robot's feedback is fresh and `pred` holds.
  bool waitFeedback(const std::function<bool(const RobotFeedback&)>& pred, int ms = 5000) {
    return waitFor([&] { return serial_->feedback().link_ok && pred(serial_->feedback()); }, ms);
  }
  static double metres(int counts) { return 2 * std::numbers::pi * 0.075 * counts / 4096; }

  ParamSet params_;
  test::PtyLink link_;
  std::unique_ptr<test::Pty> pty_;
  std::unique_ptr<robot::RobotEndpoint> robot_;
  std::unique_ptr<SerialRobot> serial_;
  QStringList holds_, estops_, problems_;
};

TEST_F(SerialRobotTest, ARebootedRobotRebasesTheOdometryAndNothingJumps) {
  measure(0, 0);
  ASSERT_TRUE(waitFeedback([](const RobotFeedback&) { return true; }));
  measure(1000, 1000);  // 11.5 cm straight ahead
  ASSERT_TRUE(waitFeedback([](const RobotFeedback& f) { return f.odometry.z > 0.1; }));
  const double z = serial_->feedback().odometry.z;
  EXPECT_NEAR(z, metres(1000), 1e-6);
  const double t_before = serial_->robotTime();
  // The robot reboots (a new device behind the path, counts and clock from zero).
  robot_.reset();
  pty_->closeAll();
  ASSERT_TRUE(waitFor([&] { return !serial_->feedback().link_ok; }, 5000));
  makeRobot();
  measure(0, 0);
  ASSERT_TRUE(waitFor([&] { return holds_.filter("session restarted").size() == 1; }, 5000))
      << holds_.join(" | ").toStdString();
  ASSERT_TRUE(waitFeedback([](const RobotFeedback&) { return true; }));
  measure(100, 100);  // and on from there
  ASSERT_TRUE(waitFeedback([&](const RobotFeedback& f) { return f.odometry.z > z + 0.005; }));
  EXPECT_NEAR(serial_->feedback().odometry.z, z + metres(100), 1e-6);
  EXPECT_GE(serial_->robotTime(), t_before);  // the run's clock goes on
}

TEST_F(SerialRobotTest, OneStateWithAWheelTickJumpIsRefusedAndTheOdometryKept) {
  measure(0, 0);
  ASSERT_TRUE(waitFeedback([](const RobotFeedback&) { return true; }));
  measure(1 << 30, 0);  // +2^30 counts in one State
  ASSERT_TRUE(waitFor([&] { return problems_.filter("left_ticks jumped").size() > 0; }, 3000))
      << problems_.join(" | ").toStdString();
  measure(0, 0);
  ASSERT_TRUE(waitFeedback([](const RobotFeedback&) { return true; }));
  EXPECT_TRUE(holds_.filter("robot state refused").size() > 0);
  const RobotFeedback f = serial_->feedback();
  EXPECT_NEAR(f.odometry.x, 0, 1e-9);
  EXPECT_NEAR(f.odometry.z, 0, 1e-9);
  EXPECT_NEAR(f.odometry.heading, 0, 1e-9);
  EXPECT_TRUE(waitFor([&] { return serial_->linkStats().refused_states >= 1; }, 3000));
}

TEST_F(SerialRobotTest, EveryFaultBitHasItsReaction) {
  measure(0, 0);
  ASSERT_TRUE(waitFeedback([](const RobotFeedback&) { return true; }));
  EXPECT_TRUE(serial_->blockingFault().isEmpty());
  const struct {
    std::uint16_t bit;
    const char* blocking;  // blockingFault() while set (nullptr: none)
    const char* hold;      // a hold naming this (nullptr: none)
    const char* problem;   // a message naming this (nullptr: none)
  } cases[] = {
      {robot::kFaultEstop, "the robot's E-stop is pressed", nullptr, nullptr},
      {robot::kFaultMotor, "robot motor fault", "robot motor fault", nullptr},
      {robot::kFaultEncoder, "robot encoder fault", "robot encoder fault", nullptr},
      {robot::kFaultJointLimit, "a joint is at its limit", "a joint is at its limit", nullptr},
      {robot::kFaultGripper, "the gripper did not reach its position",
       "the gripper did not reach its position", nullptr},
      {robot::kFaultLowBattery, nullptr, nullptr, "robot battery low"},
      {robot::kFaultCommandTimeout, nullptr, "the robot's watchdog stopped it", nullptr},
      {robot::kFaultInvalidCommand, nullptr, "the robot rejected a command", nullptr},
  };
  for (const auto& c : cases) {
    holds_.clear();
    problems_.clear();
    estops_.clear();
    measure(0, 0, c.bit);
    ASSERT_TRUE(waitFor(
        [&] {
          return !serial_->blockingFault().isEmpty() || !problems_.isEmpty() || !holds_.isEmpty();
        },
        3000))
        << c.bit;
    if (c.blocking) {
      EXPECT_EQ(serial_->blockingFault(), c.blocking);
    }
    if (c.hold) {
      EXPECT_TRUE(holds_.filter(c.hold).size() == 1) << holds_.join("|").toStdString();
    }
    if (c.problem) {
      EXPECT_TRUE(problems_.filter(c.problem).size() == 1);
    }
    EXPECT_EQ(estops_.size(), c.bit == robot::kFaultEstop ? 1 : 0) << c.bit;
    measure(0, 0);
    ASSERT_TRUE(waitFor([&] { return serial_->blockingFault().isEmpty(); }, 3000));
  }
}

}  // namespace
}  // namespace visgrasp
