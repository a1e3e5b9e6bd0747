// The engine: ticks on the simulator, parameter changes at tick boundaries, e-stop, recording
// and a replay that reproduces the recorded features, bad sources.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <fstream>

#include "runtime/engine.h"
#include "runtime/frame_source.h"
#include "sim/sim_run.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

QString scenario(const char* name) {
  return QString("sim:%1/scenarios/%2.yaml").arg(VISGRASP_RESOURCE_DIR, name);
}

struct QtApp {
  QtApp() {
    if (!QCoreApplication::instance()) {
      static int argc = 1;
      static char arg0[] = "engine_tests";
      static char* argv[] = {arg0, nullptr};
      static QCoreApplication app(argc, argv);
    }
  }
};

class EngineTest : public ::testing::Test {
 protected:
  QtApp app_;
  Engine engine_;
  QStringList failures_;
  void SetUp() override {
    QObject::connect(&engine_, &Engine::failed, [this](const QString& m) { failures_ << m; });
  }
};

TEST_F(EngineTest, TicksOnTheSimulatorAndApproaches) {
  ASSERT_TRUE(engine_.open(scenario("thesis-experiment"), "sim", Pace::Fast)) << failures_.join(";").toStdString();
  EXPECT_EQ(engine_.runFor(1.0), 30);
  const SnapshotPtr s = engine_.latest();
  ASSERT_TRUE(s);
  EXPECT_EQ(s->tick, 29);
  EXPECT_EQ(s->frame.cols, 640);
  EXPECT_TRUE(s->truth.has_value());
  EXPECT_TRUE(s->record.far_found || s->record.near_found);
  EXPECT_NE(s->record.behavior, Behavior::Idle);
}

// Equal as numbers, NaN equal to NaN (features not seen).
template <typename V>
bool same(const V& a, const V& b) {
  for (int i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  return true;
}

// One closed loop (issue 16): the engine on sim:demo ticks exactly as `simulate demo` does,
// tick for tick, record for record, event for event, to the grasp.
TEST_F(EngineTest, ASimSourceTicksAsSimulateDoes) {
  const Scenario sc = loadScenario(std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/demo.yaml");
  const RunResult sim = runScenario(sc);
  ASSERT_EQ(sim.summary.outcome, "grasped");
  ASSERT_TRUE(engine_.open(scenario("demo"), "sim", Pace::Fast));
  size_t event = 0;
  for (const TickRecord& want : sim.ticks) {
    ASSERT_TRUE(engine_.tickOnce()) << want.frame;
    const SnapshotPtr s = engine_.latest();
    const TickRecord& got = s->record;
    ASSERT_EQ(got.frame, want.frame);
    ASSERT_EQ(got.time, want.time) << want.frame;
    ASSERT_EQ(got.far_found, want.far_found) << want.frame;
    ASSERT_EQ(got.near_found, want.near_found) << want.frame;
    ASSERT_TRUE(same(got.far, want.far)) << want.frame;
    ASSERT_TRUE(same(got.near, want.near)) << want.frame;
    ASSERT_TRUE(same(got.features, want.features)) << want.frame;
    ASSERT_TRUE(same(got.desired, want.desired)) << want.frame;
    ASSERT_TRUE(same(got.depth_est, want.depth_est)) << want.frame;
    ASSERT_TRUE(same(got.depth_true, want.depth_true)) << want.frame;
    ASSERT_EQ(got.u, want.u) << want.frame;
    ASSERT_EQ(got.arm.theta1, want.arm.theta1) << want.frame;
    ASSERT_EQ(got.arm.theta2, want.arm.theta2) << want.frame;
    ASSERT_EQ(got.base.x, want.base.x) << want.frame;
    ASSERT_EQ(got.base.z, want.base.z) << want.frame;
    ASSERT_EQ(got.base.heading, want.base.heading) << want.frame;
    ASSERT_EQ(got.behavior, want.behavior) << want.frame;
    for (const auto& e : s->events) {
      ASSERT_LT(event, sim.events.size());
      EXPECT_EQ(e.text(), sim.events[event].text());
      ++event;
    }
  }
  EXPECT_EQ(event, sim.events.size());
  EXPECT_EQ(engine_.latest()->record.behavior, Behavior::Done);
}

TEST_F(EngineTest, ParametersChangeAtTheNextTickBoundary) {
  ASSERT_TRUE(engine_.open(scenario("thesis-experiment"), "sim", Pace::Fast));
  ASSERT_TRUE(engine_.tickOnce());
  const Behavior before = engine_.latest()->record.behavior;
  ASSERT_TRUE(before == Behavior::ApproachFar || before == Behavior::ApproachNear);
  ParamSet p = engine_.params();
  // Both at once (one set, applied atomically): no such target, and no prediction after loss.
  p.set("behavior.target_id", 7);
  p.set("behavior.lost_hold", 0.0);
  engine_.setParams(p);
  EXPECT_EQ(engine_.params().getInt("behavior.target_id"), 7);  // pending
  EXPECT_EQ(engine_.latest()->record.behavior, before);          // nothing applied mid-run
  ASSERT_TRUE(engine_.tickOnce());
  EXPECT_EQ(engine_.latest()->record.behavior, Behavior::Idle);
  EXPECT_EQ(engine_.latest()->record.u, Command::Zero());
}

TEST_F(EngineTest, EmergencyStopCommandsZeroAtOnceAndLatches) {
  ASSERT_TRUE(engine_.open(scenario("thesis-experiment"), "sim", Pace::Fast));
  engine_.runFor(0.5);
  ASSERT_GT(engine_.latest()->record.u.norm(), 0.0);
  engine_.emergencyStop();
  ASSERT_TRUE(engine_.tickOnce());
  EXPECT_EQ(engine_.latest()->record.u, Command::Zero());
  EXPECT_EQ(engine_.latest()->record.behavior, Behavior::Safety);
  EXPECT_TRUE(engine_.latest()->estop);
  ASSERT_TRUE(engine_.tickOnce());
  EXPECT_EQ(engine_.latest()->record.u, Command::Zero());
  // Released, the robot stays at rest until the operator's Start (issue 14).
  engine_.clearEmergencyStop();
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(engine_.tickOnce());
    EXPECT_EQ(engine_.latest()->record.u, Command::Zero());
    EXPECT_EQ(engine_.latest()->record.behavior, Behavior::Safety);
    EXPECT_FALSE(engine_.latest()->estop);
    EXPECT_EQ(engine_.latest()->held, "emergency stop released: press Start to resume");
  }
  engine_.start();
  ASSERT_TRUE(engine_.tickOnce());
  EXPECT_NE(engine_.latest()->record.behavior, Behavior::Safety);
  EXPECT_TRUE(engine_.latest()->held.isEmpty());
  EXPECT_GT(engine_.latest()->record.u.norm(), 0.0);
}

TEST_F(EngineTest, AReplayReproducesTheRecordedFeatures) {
  QTemporaryDir dir;
  const QString run = dir.path() + "/run";
  ASSERT_TRUE(engine_.open(scenario("thesis-experiment"), "sim", Pace::Fast));
  ASSERT_TRUE(engine_.startRecording(run)) << failures_.join(";").toStdString();
  engine_.runFor(1.0);
  engine_.stopRecording();
  engine_.close();

  runtime::RunSource recorded(run);
  QString error;
  ASSERT_TRUE(recorded.open(&error)) << error.toStdString();
  const auto rows = recorded.recordedTicks();
  ASSERT_EQ(rows.size(), 30u);

  Engine replay;
  ASSERT_TRUE(replay.open("run:" + run, "none", Pace::Fast));
  long n = 0;
  int compared = 0;
  while (replay.tickOnce()) {
    const TickRecord& r = replay.latest()->record;
    ASSERT_LT(n, long(rows.size()));
    EXPECT_EQ(r.far_found, rows[size_t(n)].far_found) << n;
    if (r.far_found && rows[size_t(n)].far_found) {
      EXPECT_LT((r.far - rows[size_t(n)].far).norm(), 1e-6) << n;
      ++compared;
    }
    EXPECT_EQ(r.arm.theta1, rows[size_t(n)].arm.theta1) << n;  // recorded joints stand in
    ++n;
  }
  EXPECT_EQ(n, 30);
  EXPECT_GT(compared, 0);
}

TEST_F(EngineTest, BadSourcesAreRefusedWithAClearMessage) {
  QTemporaryDir dir;
  const QString corrupt = dir.path() + "/corrupt.avi";
  {
    QFile f(corrupt);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QByteArray(4096, '\x5a'));
  }
  EXPECT_FALSE(engine_.open("file:" + corrupt, "none", Pace::Fast));
  ASSERT_FALSE(failures_.isEmpty());
  EXPECT_TRUE(failures_.last().contains("corrupt.avi")) << failures_.last().toStdString();
  EXPECT_FALSE(engine_.open("sim:/nonexistent/scenario.yaml", "sim", Pace::Fast));
  EXPECT_TRUE(failures_.last().contains("scenario.yaml")) << failures_.last().toStdString();
  EXPECT_FALSE(engine_.open("ftp:somewhere", "none", Pace::Fast));
  EXPECT_FALSE(engine_.open(scenario("thesis-experiment"), "toaster", Pace::Fast));
  EXPECT_TRUE(failures_.last().contains("toaster"));
  EXPECT_FALSE(engine_.tickOnce());  // nothing open: no tick, no crash
}

}  // namespace
}  // namespace visgrasp
