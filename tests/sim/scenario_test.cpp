// Scenarios: the shipped ones load and converge; malformed ones are refused clearly; runs are
// deterministic for a seed.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sim/batch.h"
#include "sim/sim_run.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

std::string scenarioPath(const std::string& name) {
  return std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

struct LawCase {
  const char* scenario;
  const char* law;
};

class ThesisSimulations : public ::testing::TestWithParam<LawCase> {};

// "thesis_sim1_dls": a case's name from its scenario and law.
const auto caseName = [](const auto& info) {
  std::string n = std::string(info.param.scenario) + "_" + info.param.law;
  for (char& c : n)
    if (c == '-') c = '_';
  return n;
};

TEST_P(ThesisSimulations, ConvergeInIdealModeWithEveryLaw) {
  Scenario sc = loadScenario(scenarioPath(GetParam().scenario));
  sc.params.setFromText("far.law", GetParam().law, "test");
  finalizeScenario(sc);
  const RunResult r = runScenario(sc);
  EXPECT_EQ(r.summary.outcome, "reached");
  EXPECT_TRUE(r.summary.converged);
  EXPECT_LT(r.summary.final_error_px, sc.params.get("far.threshold"));
  // Stopped about where the desired features were taken (1 m), within the depth-estimate error.
  EXPECT_NEAR(r.summary.final_distance, sc.far.distance, 0.05);
  for (const auto& t : r.ticks) ASSERT_TRUE(t.u.allFinite());
}

INSTANTIATE_TEST_SUITE_P(
    Laws, ThesisSimulations,
    ::testing::Values(LawCase{"thesis-sim1", "thesis"}, LawCase{"thesis-sim1", "dls"},
                      LawCase{"thesis-sim1", "augmented"}, LawCase{"thesis-sim2", "thesis"},
                      LawCase{"thesis-sim2", "dls"}, LawCase{"thesis-sim2", "augmented"}),
    caseName);

TEST(ThesisSimulations, DefaultLawCutsTheThesisArmOvershoot) {
  auto run = [](const char* law) {
    Scenario sc = loadScenario(scenarioPath("thesis-sim1"));
    sc.params.setFromText("far.law", law, "test");
    finalizeScenario(sc);
    return runScenario(sc).summary;
  };
  const RunSummary thesis = run("thesis"), def = run("augmented");
  // The thesis reports large overshoot with (2.32); the tilt row removes it.
  EXPECT_GT(thesis.max_overshoot, 0.1);
  EXPECT_LT(def.max_overshoot, 0.25 * thesis.max_overshoot);
}

// The figures docs/simulator.md and README give for the thesis's simulations (ideal camera),
// pinned: a change that moves them fails here until the docs move too (issue 16, item 5).
struct DocumentedRun {
  const char* scenario;
  const char* law;
  double overshoot_deg;  // largest arm overshoot, as docs/simulator.md's table gives it
  double converge_s;     // time to converge
};
class DocumentedThesisFigures : public ::testing::TestWithParam<DocumentedRun> {};

TEST_P(DocumentedThesisFigures, MatchTheDocs) {
  Scenario sc = loadScenario(scenarioPath(GetParam().scenario));
  sc.params.setFromText("far.law", GetParam().law, "test");
  finalizeScenario(sc);
  const RunSummary s = runScenario(sc).summary;
  EXPECT_EQ(s.outcome, "reached");
  EXPECT_NEAR(s.max_overshoot * 180 / M_PI, GetParam().overshoot_deg, 0.05);
  EXPECT_NEAR(s.time_to_converge, GetParam().converge_s, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Docs, DocumentedThesisFigures,
                         ::testing::Values(DocumentedRun{"thesis-sim1", "thesis", 10.6, 16.2},
                                           DocumentedRun{"thesis-sim1", "dls", 0.7, 15.9},
                                           DocumentedRun{"thesis-sim1", "augmented", 0.0, 16.1},
                                           DocumentedRun{"thesis-sim2", "thesis", 7.6, 16.1},
                                           DocumentedRun{"thesis-sim2", "dls", 0.2, 15.9},
                                           DocumentedRun{"thesis-sim2", "augmented", 0.0, 16.1}),
                         caseName);

// A parameter's value as text (a number or a text parameter's), for comparing runs' draws.
std::string textOf(const Scenario& sc, const std::string& key) {
  if (findParam(key)->type == ParamType::Text) return sc.params.getText(key);
  char number[32];
  std::snprintf(number, sizeof number, "%.17g", sc.params.get(key));
  return number;
}

// The batch at a small N, as docs/behaviours.md gives it (`visgrasp-cli simulate --batch 20
// --seed 1 --camera ideal [--mismatch M] --law augmented --law thesis`): pinned, so a change that
// moves it fails until the docs move too.
int batchGrasped(const char* law, Mismatch mismatch) {
  Scenario base = loadScenario(scenarioPath("demo"));
  base.params.setFromText("sim.camera", "ideal", "test");
  finalizeScenario(base);
  BatchOptions opt;
  opt.count = 20;
  opt.seed = 1;
  opt.mismatch = mismatch;
  std::vector<BatchRun> runs;
  for (Scenario sc : makeBatch(base, opt)) {
    sc.params.setFromText("far.law", law, "test");
    sc.params.setFromText("near.law", law, "test");
    BatchRun r;
    r.moving = sc.world.motion.kind != TargetMotion::Kind::Static;
    r.summary = runScenario(sc).summary;
    runs.push_back(r);
  }
  return summarizeBatch(law, runs).grasped;
}

TEST(DocumentedBatch, TwentyIdealGraspsPerLawAsTheDocsSay) {
  EXPECT_EQ(batchGrasped("augmented", Mismatch::None), 20);
  EXPECT_EQ(batchGrasped("thesis", Mismatch::None), 0);
  EXPECT_EQ(batchGrasped("augmented", Mismatch::Realistic), 20);
  EXPECT_EQ(batchGrasped("thesis", Mismatch::Realistic), 1);
  EXPECT_EQ(batchGrasped("augmented", Mismatch::Harsh), 17);
  EXPECT_EQ(batchGrasped("thesis", Mismatch::Harsh), 2);
}

// The rendered realistic batch (docs/behaviours.md: `visgrasp-cli simulate --batch 200 --seed 1
// --mismatch realistic --law augmented`, 99.5 %) through the detector: runs 13 and 95, which lost
// the can at the grasp pose until the near bar ended at the limb (a wall or the can's shadow
// beside it), grasp; run 12 (the camera pitched 26 deg down: the far pattern never found, the
// bar's stripe count a quarter off between its outermost columns), which timed out until the
// count was read between the refined silhouettes, grasps; run 46 (a can moving away during the
// grasp's drive) is the one it fails.
TEST(DocumentedBatch, RenderedRealisticRunsAsTheDocsSay) {
  const Scenario base = loadScenario(scenarioPath("demo"));
  ASSERT_EQ(base.params.getChoice("sim.camera"), "rendered");
  BatchOptions opt;
  opt.count = 200;
  opt.seed = 1;
  opt.mismatch = Mismatch::Realistic;
  const std::vector<Scenario> batch = makeBatch(base, opt);
  ASSERT_EQ(batch.size(), 200u);
  for (auto [run, outcome] :
       {std::pair{13, "grasped"}, {95, "grasped"}, {12, "grasped"}, {46, "missed"}})
    EXPECT_EQ(runScenario(batch[size_t(run)]).summary.outcome, outcome) << "run " << run;
}

// The arm starts anywhere over its range (issue 16): it travels, and its start angles spread.
TEST(DocumentedBatch, TheArmStartsAwayFromItsGoal) {
  Scenario base = loadScenario(scenarioPath("demo"));
  BatchOptions opt;
  opt.count = 20;
  double lo = 1e9, hi = -1e9;
  int far_from_goal = 0;
  for (const Scenario& sc : makeBatch(base, opt)) {
    lo = std::min(lo, sc.world.start_arm.theta1);
    hi = std::max(hi, sc.world.start_arm.theta1);
    far_from_goal += std::abs(sc.world.start_arm.theta1 - sc.far.arm.theta1) > 0.1;
  }
  EXPECT_GT(hi - lo, 0.5);  // of the shoulder's 1.05 rad range
  EXPECT_GE(far_from_goal, 10);
}

// The operator's --param reaches every run of a batch, over what the mismatch draws for the
// controller (the latency it knows), and leaves each run's world as drawn (issue 16).
TEST(Batch, AParamIsSetOnEveryRunAndLeavesItsWorldAsDrawn) {
  Scenario base = loadScenario(scenarioPath("demo"));
  BatchOptions opt;
  opt.count = 6;
  opt.mismatch = Mismatch::Realistic;
  const std::vector<Scenario> drawn = makeBatch(base, opt);
  opt.params = {"behavior.latency=0", "near.k_v=0.3"};
  const std::vector<Scenario> set = makeBatch(base, opt);
  ASSERT_EQ(set.size(), drawn.size());
  for (size_t i = 0; i < set.size(); ++i) {
    EXPECT_GT(drawn[i].params.get("behavior.latency"), 0.0);  // drawn: the middle of the range
    EXPECT_EQ(set[i].params.get("behavior.latency"), 0.0);
    EXPECT_EQ(set[i].params.get("near.k_v"), 0.3);
    EXPECT_NE(drawn[i].params.get("near.k_v"), 0.3);
    // The world: the same draw.
    EXPECT_EQ(set[i].seed, drawn[i].seed);
    EXPECT_EQ(set[i].world.start_arm.theta1, drawn[i].world.start_arm.theta1);
    EXPECT_EQ(set[i].world.start_arm.theta2, drawn[i].world.start_arm.theta2);
    EXPECT_EQ(set[i].world.target_start, drawn[i].world.target_start);
    EXPECT_EQ(set[i].world.motion.velocity, drawn[i].world.motion.velocity);
    EXPECT_EQ(set[i].camera, drawn[i].camera);
    EXPECT_EQ(set[i].support_y, drawn[i].support_y);
    std::vector<std::string> keys = mismatchKeys();
    keys.insert(keys.end(), lookKeys().begin(), lookKeys().end());
    for (const std::string& key : keys) {
      if (key == "behavior.latency") continue;
      EXPECT_EQ(textOf(set[i], key), textOf(drawn[i], key)) << key;
    }
  }
  // A key of the world the mismatch draws is refused, naming it; with --mismatch none it is set.
  opt.params = {"world.latency=0.1"};
  try {
    makeBatch(base, opt);
    ADD_FAILURE() << "world.latency was not refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("world.latency"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("realistic"), std::string::npos) << e.what();
  }
  opt.mismatch = Mismatch::None;
  base.params.applyOverride("world.latency=0.1");  // as the command line sets it on the base
  for (const Scenario& sc : makeBatch(base, opt)) EXPECT_EQ(sc.params.get("world.latency"), 0.1);
}

// The look is drawn apart from the mismatch (--look): each draws its own keys as it would with
// the other at its own level, and leaves the other's at the scenario's.
TEST(Batch, TheLookIsDrawnApartFromTheMismatch) {
  const Scenario base = loadScenario(scenarioPath("demo"));
  auto batch = [&](Mismatch mismatch, std::optional<Mismatch> look) {
    BatchOptions opt;
    opt.count = 5;
    opt.mismatch = mismatch;
    opt.look = look;
    return makeBatch(base, opt);
  };
  const std::vector<Scenario> both = batch(Mismatch::Harsh, Mismatch::Harsh);
  const std::vector<Scenario> world = batch(Mismatch::Harsh, Mismatch::None);
  const std::vector<Scenario> look = batch(Mismatch::None, Mismatch::Harsh);
  ASSERT_EQ(both.size(), 5u);
  // By default the look is none in the model's world and realistic in a mismatched one (the
  // harsh world is a harsher robot and timing): the same looks as --look realistic.
  const std::vector<Scenario> harsh = batch(Mismatch::Harsh, std::nullopt);
  const std::vector<Scenario> harsh_realistic = batch(Mismatch::Harsh, Mismatch::Realistic);
  const std::vector<Scenario> none = batch(Mismatch::None, std::nullopt);
  ASSERT_EQ(harsh.size(), 5u);
  ASSERT_EQ(none.size(), 5u);
  for (size_t i = 0; i < harsh.size(); ++i)
    for (const std::string& key : lookKeys()) {
      EXPECT_EQ(textOf(harsh[i], key), textOf(harsh_realistic[i], key)) << key;
      EXPECT_EQ(textOf(none[i], key), textOf(base, key)) << key;
    }
  ASSERT_EQ(world.size(), 5u);
  ASSERT_EQ(look.size(), 5u);
  int looks_differ = 0;
  for (size_t i = 0; i < both.size(); ++i) {
    for (const std::string& key : mismatchKeys()) {
      EXPECT_EQ(textOf(world[i], key), textOf(both[i], key)) << key;
      EXPECT_EQ(textOf(look[i], key), textOf(base, key)) << key;
    }
    for (const std::string& key : lookKeys()) {
      EXPECT_EQ(textOf(world[i], key), textOf(base, key)) << key;
      EXPECT_EQ(textOf(look[i], key), textOf(both[i], key)) << key;
      looks_differ += textOf(both[i], key) != textOf(base, key);
    }
  }
  EXPECT_GE(looks_differ, 5 * 6);  // the light and the gloss are drawn on every run
  // A look's key is the operator's when no look is drawn, and refused when one is.
  BatchOptions opt;
  opt.count = 2;
  opt.mismatch = Mismatch::Harsh;
  opt.look = Mismatch::None;
  opt.params = {"render.light_azimuth=1.5"};
  for (const Scenario& sc : makeBatch(base, opt))
    EXPECT_EQ(sc.params.get("render.light_azimuth"), 1.5);
  opt.look = Mismatch::Realistic;
  EXPECT_THROW(makeBatch(base, opt), ConfigError);
}

TEST(ThesisSimulations, TrueDepthsReduceTheThesisOvershoot) {
  auto run = [](const char* name) {
    Scenario sc = loadScenario(scenarioPath(name));
    sc.params.setFromText("far.law", "thesis", "test");
    finalizeScenario(sc);
    return runScenario(sc).summary;
  };
  EXPECT_LT(run("thesis-sim2").max_overshoot, run("thesis-sim1").max_overshoot);
}

TEST(Scenarios, EveryShippedScenarioLoads) {
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(VISGRASP_RESOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadScenario(e.path().string())) << e.path();
  }
}

TEST(Scenarios, SameSeedSameRunOtherSeedOtherRun) {
  Scenario sc = loadScenario(scenarioPath("thesis-sim1"));
  sc.params.set("sim.ideal_noise_px", 0.5);
  sc.params.set("sim.ideal_dropout", 0.05);
  sc.duration = 3.0;
  auto features = [&](unsigned seed) {
    sc.seed = seed;
    std::vector<double> out;
    for (const auto& t : runScenario(sc).ticks) out.push_back(t.far_found ? t.far[0] : -1.0);
    return out;
  };
  EXPECT_EQ(features(7), features(7));
  EXPECT_NE(features(7), features(8));
}

class BadScenario : public ::testing::Test {
 protected:
  std::string dir_ =
      (std::filesystem::temp_directory_path() / ("visgrasp_scen_" + std::to_string(::getpid())))
          .string();
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Writes the sim1 scenario with one text replacement and returns the loader's message.
  std::string refusal(const std::string& from, const std::string& to) {
    std::ifstream in(scenarioPath("thesis-sim1"));
    std::string s((std::istreambuf_iterator<char>(in)), {});
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    const std::string path = dir_ + "/bad.yaml";
    std::ofstream(path) << s;
    try {
      loadScenario(path);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(BadScenario, IsRefusedWithFileKeyAndReason) {
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"duration: 60", "duration: -3", "scenario.duration"},
      {"duration: 60", "duration: soon", "scenario.duration must be a number"},
      {"position: [ 1.0, 0.05, 5.0 ]", "position: [ 1.0, 5.0 ]", "target.position needs three"},
      {"position: [ 1.0, 0.05, 5.0 ]", "position: [ 1.0, 0.9, 5.0 ]", "below the floor"},
      {"spec: default.yaml", "spec: nosuch.yaml", "nosuch.yaml"},
      {"camera: ideal", "camera: infrared", "sim.camera"},
      {"depth: width", "depth: width\n   nonsense: 3", "unknown key 'sim.nonsense'"},
      {"distance: 1.0", "distance: 0.01", "desired.far.distance"},
      {"theta1: 0\n      theta2: 0\nsim", "theta1: 1.5\n      theta2: 0\nsim", "not fully in view"},
      {"target:", "targets:", "missing section 'target'"},
      {"   x: 0\n", "   x: .nan\n", "robot_start.x"},
  };
  for (const auto& c : cases) {
    const std::string msg = refusal(c.from, c.to);
    EXPECT_NE(msg.find("bad.yaml"), std::string::npos) << c.to << " -> " << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.to << " -> " << msg;
  }
}

TEST_F(BadScenario, NotYamlAtAllIsRefused) {
  const std::string path = dir_ + "/garbage.yaml";
  std::ofstream(path) << "\x01\x02 this is: [not yaml\n";
  EXPECT_THROW(loadScenario(path), ConfigError);
  EXPECT_THROW(loadScenario(dir_ + "/missing.yaml"), ConfigError);
}

}  // namespace
}  // namespace visgrasp
