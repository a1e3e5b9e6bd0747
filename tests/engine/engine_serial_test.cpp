// The engine closing the loop over a real pty (issue 6): the simulator's robot runs as firmware
// (SimFirmware: World + RobotEndpoint) on the pty's master side, the engine drives it through
// SerialRobot on the slave side exactly as it would a real robot. Truth comes from the firmware's
// world, not from anything the engine computed.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <cstdio>

#include "../robot/pty_fixture.h"
#include "runtime/engine.h"
#include "runtime/robot.h"
#include "runtime/sim_firmware.h"
#include "sim/scenario.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

using test::waitFor;

const std::string kScenario = std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/demo.yaml";

class EngineSerialTest : public ::testing::Test {
 protected:
  void SetUp() override { test::ensureApp(); }

  // Starts the firmware on a new pty and opens the engine on it.
  void open(const robot::EndpointSettings& settings = {}) {
    firmware_ = std::make_unique<SimFirmware>(loadScenario(kScenario).world, settings);
    QString path, error;
    ASSERT_TRUE(firmware_->endpoint().openPty(&path, &error)) << error.toStdString();
    firmware_->start();
    QObject::connect(&engine_, &Engine::failed, [this](const QString& m) { failures_ << m; });
    QObject::connect(&engine_, &Engine::finished, [this](const QString& o) { outcome_ = o; });
    QObject::connect(&engine_, &Engine::engineEvent,
                     [this](double, const QString& kind, const QString& text) {
                       events_ << kind + ": " + text;
                     });
    robot_uri_ = "serial:" + path;
    ASSERT_TRUE(engine_.open(QString::fromStdString("sim:" + kScenario), robot_uri_, Pace::Fast))
        << failures_.join("; ").toStdString();
  }
  // Runs the engine (real time: a robot keeps its own clock) until it reports an outcome.
  // The loop is closed in real time at 30 Hz, which needs an optimised build: a Debug (and
  // sanitizer) build renders a frame in ~0.4 s, so the robot would move 12x further per command
  // than the controller assumes.
  void runToOutcome(int timeout_ms) {
    engine_.start();
    ASSERT_TRUE(waitFor([this] { return !outcome_.isEmpty(); }, timeout_ms))
        << "no outcome; events: " << events_.join(" | ").toStdString();
    engine_.pause();
  }
  robot::LinkStats hostStats() const { return engine_.robot()->linkStats(); }

  Engine engine_;
  std::unique_ptr<SimFirmware> firmware_;
  QStringList failures_, events_;
  QString outcome_, robot_uri_;
};

TEST_F(EngineSerialTest, GraspClosedOverTheSerialLink) {
#ifndef NDEBUG
  GTEST_SKIP() << "a real-time grasp needs an optimised build (RelWithDebInfo or Release)";
#endif
  open();
  runToOutcome(60000);
  EXPECT_EQ(outcome_, "grasped") << events_.join(" | ").toStdString();
  // The robot's own world holds the can: the grasp happened there, not in the engine's picture.
  EXPECT_EQ(firmware_->world().sensors().gripper, GripperState::Holding);
  // The pose the engine rendered from (odometry over the line, from the scenario's start) is
  // the robot's true pose to within encoder quantisation.
  const SnapshotPtr last = engine_.latest();
  ASSERT_TRUE(last);
  const BasePose& truth = firmware_->world().truth().base;
  EXPECT_NEAR(last->record.base.x, truth.x, 0.01);
  EXPECT_NEAR(last->record.base.z, truth.z, 0.01);
  EXPECT_NEAR(last->record.base.heading, truth.heading, 0.01);
  EXPECT_EQ(last->link_state, "streaming");
  EXPECT_GT(last->link_stats.frames_received, 100u);
  EXPECT_EQ(last->link_stats.resyncs, 0u);
  EXPECT_TRUE(failures_.isEmpty()) << failures_.join("; ").toStdString();
}

TEST_F(EngineSerialTest, GraspSurvivesTenPercentCorruptFramesEachWayAndCountsEveryOne) {
#ifndef NDEBUG
  GTEST_SKIP() << "a real-time grasp needs an optimised build (RelWithDebInfo or Release)";
#endif
  robot::EndpointSettings settings;
  settings.faults.tx_corrupt = 0.10;  // robot -> engine
  settings.faults.rx_corrupt = 0.10;  // engine -> robot
  settings.faults.seed = 7;
  open(settings);
  runToOutcome(60000);
  EXPECT_EQ(outcome_, "grasped") << events_.join(" | ").toStdString();
  EXPECT_EQ(firmware_->world().sensors().gripper, GripperState::Holding);

  // Stop the robot's side, then account for every frame once nothing is in flight.
  robot::RobotEndpoint& ep = firmware_->endpoint();
  ep.setSilent(true);
  const robot::EndpointStats& r = ep.stats();
  ASSERT_GT(r.corrupted, 20u);
  ASSERT_GT(r.rx_corrupted, 20u);
  // Robot -> engine: every frame sent arrived intact or was corrupted (none was accepted
  // corrupted), and each corrupted one was counted as a bad frame (twice at most, when the
  // flipped bit made a 0x00 and split it).
  EXPECT_TRUE(waitFor(
      [&] { return hostStats().frames_received + r.corrupted == ep.stats().frames_sent; }, 3000))
      << hostStats().frames_received << " + " << r.corrupted << " vs " << r.frames_sent;
  EXPECT_GE(hostStats().resyncs, r.corrupted);
  EXPECT_LE(hostStats().resyncs, 2 * r.corrupted);
  // Engine -> robot: the same for the commands (the host keeps sending heartbeats, so wait for
  // a moment with none on the wire).
  EXPECT_TRUE(waitFor(
      [&] { return ep.stats().rx.frames + ep.stats().rx_corrupted == hostStats().frames_sent; },
      3000))
      << ep.stats().rx.frames << " + " << ep.stats().rx_corrupted << " vs "
      << hostStats().frames_sent;
  std::printf(
      "robot->engine: %llu sent, %llu corrupted, %llu bad frames counted; engine->robot: "
      "%llu sent, %llu corrupted, %llu bad frames counted\n",
      (unsigned long long)r.frames_sent, (unsigned long long)r.corrupted,
      (unsigned long long)hostStats().resyncs, (unsigned long long)hostStats().frames_sent,
      (unsigned long long)ep.stats().rx_corrupted, (unsigned long long)ep.stats().rx.errors());
  EXPECT_GE(ep.stats().rx.errors(), ep.stats().rx_corrupted);
  EXPECT_LE(ep.stats().rx.errors(), 2 * ep.stats().rx_corrupted);
}

TEST_F(EngineSerialTest, SilentRobotIsReportedLostAndStoppedAndHeldUntilStart) {
  open();
  engine_.start();
  // Moving towards the target, commanded over the line.
  ASSERT_TRUE(waitFor([&] { return firmware_->applied().norm() > 0 && engine_.latest(); }, 10000));
  ASSERT_EQ(engine_.latest()->link_state, "streaming");
  firmware_->endpoint().setSilent(true);  // still obeys commands, answers nothing
  ASSERT_TRUE(waitFor([&] { return engine_.latest()->link_state == "lost"; }, 3000));
  // Safety takes over: zero velocity commanded, and the robot really stops (its own world).
  ASSERT_TRUE(waitFor(
      [&] {
        const SnapshotPtr s = engine_.latest();
        return s->record.behavior == Behavior::Safety && s->record.u == Command::Zero() &&
               firmware_->applied() == Command::Zero() && firmware_->world().truth().v == 0 &&
               firmware_->world().truth().w == 0;
      },
      3000));
  EXPECT_TRUE(events_.filter("robot link lost").size() > 0) << events_.join(" | ").toStdString();
  EXPECT_TRUE(outcome_.isEmpty());
  // The robot speaks again (issue 14): the link streams, but nothing resumes by itself.
  firmware_->endpoint().setSilent(false);
  ASSERT_TRUE(waitFor(
      [&] {
        const SnapshotPtr s = engine_.latest();
        return s->link_state == "streaming" && s->held == "link restored: press Start to resume";
      },
      5000))
      << engine_.latest()->held.toStdString();
  const long streaming_since = engine_.latest()->tick;
  ASSERT_TRUE(waitFor([&] { return engine_.latest()->tick > streaming_since + 30; }, 5000));
  EXPECT_EQ(engine_.latest()->record.u, Command::Zero());
  EXPECT_EQ(firmware_->applied(), Command::Zero());
  EXPECT_TRUE(events_.filter("held: link restored: press Start to resume").size() == 1)
      << events_.join(" | ").toStdString();
  // The operator's Start: the approach goes on.
  engine_.start();
  ASSERT_TRUE(waitFor(
      [&] {
        const SnapshotPtr s = engine_.latest();
        return s->held.isEmpty() && s->record.behavior != Behavior::Safety &&
               firmware_->applied().norm() > 0;
      },
      5000));
  engine_.pause();
}

TEST_F(EngineSerialTest, ThreeRunsInARowOnOneRobotAllGrasp) {
#ifndef NDEBUG
  GTEST_SKIP() << "a real-time grasp needs an optimised build (RelWithDebInfo or Release)";
#endif
  open();  // one robot-sim for all three runs; the engine (a new host each time) reopens
  for (int run = 0; run < 3; ++run) {
    if (run > 0) {
      outcome_.clear();
      ASSERT_TRUE(engine_.open(QString::fromStdString("sim:" + kScenario), robot_uri_, Pace::Fast));
    }
    runToOutcome(60000);
    EXPECT_EQ(outcome_, "grasped") << "run " << run << ": " << events_.join(" | ").toStdString();
    engine_.close();
  }
}

TEST_F(EngineSerialTest, TheRobotsOwnEstopLatchesTheHostsEstop) {
  open();
  engine_.start();
  ASSERT_TRUE(waitFor([&] { return firmware_->applied().norm() > 0 && engine_.latest(); }, 10000));
  firmware_->setHardwareFaults(robot::kFaultEstop);  // the robot's red button
  ASSERT_TRUE(waitFor([&] { return engine_.emergencyStopped(); }, 3000));
  ASSERT_TRUE(waitFor(
      [&] {
        return engine_.latest()->estop && engine_.latest()->record.u == Command::Zero() &&
               firmware_->applied() == Command::Zero();
      },
      3000));
  EXPECT_TRUE(events_.filter("robot E-stop pressed").size() == 1)
      << events_.join(" | ").toStdString();
  // Releasing the host's e-stop while the robot's is pressed moves nothing; Start is refused.
  engine_.clearEmergencyStop();
  engine_.start();
  const long t0 = engine_.latest()->tick;
  ASSERT_TRUE(waitFor([&] { return engine_.latest()->tick > t0 + 15; }, 5000));
  EXPECT_EQ(engine_.latest()->held, "cannot start: the robot's E-stop is pressed");
  EXPECT_EQ(firmware_->applied(), Command::Zero());
  // Released at the robot: the operator's Start moves it again.
  firmware_->setHardwareFaults(0);
  ASSERT_TRUE(waitFor([&] { return engine_.robot()->blockingFault().isEmpty(); }, 3000));
  engine_.start();
  ASSERT_TRUE(waitFor([&] { return firmware_->applied().norm() > 0; }, 5000));
  engine_.pause();
}

}  // namespace
}  // namespace visgrasp
