// The parameter table and the YAML loaders: good files load, bad ones are refused clearly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

#include "config/models.h"
#include "config/params.h"
#include "visgrasp_paths.h"

namespace visgrasp {
namespace {

class ParamFiles : public ::testing::Test {
 protected:
  std::filesystem::path dir_ = std::filesystem::temp_directory_path() /
                               ("visgrasp_params_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  // Loads and returns the error message ("" when it loaded).
  std::string refusal(const std::string& path, std::vector<std::string> required) {
    ParamSet p;
    try {
      p.loadFile(path, required);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
};

TEST(ParamTable, EveryEntryIsWellFormedAndDeclaredOnce) {
  std::set<std::string> names;
  for (const auto& d : paramTable()) {
    EXPECT_TRUE(names.insert(d.name).second) << "declared twice: " << d.name;
    EXPECT_FALSE(d.description.empty()) << d.name;
    EXPECT_NE(d.name.find('.'), std::string::npos) << d.name;
    if (d.type == ParamType::Real || d.type == ParamType::Int) {
      EXPECT_LE(d.min, d.def) << d.name;
      EXPECT_LE(d.def, d.max) << d.name;
    }
    if (d.type == ParamType::Choice) {
      EXPECT_LT(size_t(d.def), d.choices.size()) << d.name;
    }
  }
  for (const char* required : {"robot.L1", "robot.L2", "robot.L3", "robot.theta_x",
                               "robot.wheel_base", "robot.wheel_radius", "robot.theta1_min",
                               "robot.theta1_max", "camera.lx", "camera.ly", "camera.cx",
                               "camera.cy", "camera.width", "camera.height"})
    EXPECT_NE(findParam(required), nullptr) << required;
}

TEST(ParamTable, ShoulderIsLimitedToThirtyDegreesByDefault) {
  const RobotModel m = RobotModel::fromParams(ParamSet());
  EXPECT_NEAR(m.theta1_max, 30 * std::numbers::pi / 180, 1e-4);
  EXPECT_NEAR(m.theta1_min, -30 * std::numbers::pi / 180, 1e-4);
}

TEST_F(ParamFiles, ShippedProfilesLoadComplete) {
  ParamSet p;
  p.loadFile(std::string(VISGRASP_RESOURCE_DIR) + "/robots/default.yaml", {"robot."});
  p.loadFile(std::string(VISGRASP_RESOURCE_DIR) + "/cameras/default.yaml", {"camera."});
  EXPECT_EQ(RobotModel::fromParams(p).L1, RobotModel::fromParams(ParamSet()).L1);
}

TEST_F(ParamFiles, SavedProfileLoadsBackIdentical) {
  ParamSet a;
  a.set("robot.L1", 0.42);
  a.setFromText("far.law", "dls", "test");
  a.set("near.adaptive", 1.0);
  const std::string path = (dir_ / "all.yaml").string();
  a.saveFile(path);
  ParamSet b;
  b.loadFile(path, {"robot.", "camera.", "far.", "near."});
  EXPECT_TRUE(a == b);
  EXPECT_EQ(b.getChoice("far.law"), "dls");
}

TEST_F(ParamFiles, OpenCvCalibrationFileLoadsAsItIs) {
  const std::string path = write("calib.yaml", R"(%YAML:1.0
---
calibration_time: "today"
image_width: 800
image_height: 600
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 700.5, 0., 401.2, 0., 702.25, 299.7, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ 0.1, -0.2, 0., 0., 0. ]
)");
  ParamSet p;
  p.loadFile(path, {"camera."});
  const CameraModel c = CameraModel::fromParams(p);
  EXPECT_DOUBLE_EQ(c.lx, 700.5);
  EXPECT_DOUBLE_EQ(c.ly, 702.25);
  EXPECT_DOUBLE_EQ(c.cx, 401.2);
  EXPECT_DOUBLE_EQ(c.cy, 299.7);
  EXPECT_EQ(c.width, 800);
  EXPECT_EQ(c.height, 600);
}

TEST_F(ParamFiles, MalformedProfilesAreRefusedNamingFileKeyAndRange) {
  ParamSet defaults;
  defaults.saveFile((dir_ / "robot.yaml").string(), {"robot."});
  std::ifstream in(dir_ / "robot.yaml");
  const std::string good((std::istreambuf_iterator<char>(in)), {});
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };

  std::string msg = refusal(write("range.yaml", replaced("L1: 0.4", "L1: 7.5")), {"robot."});
  EXPECT_NE(msg.find("range.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("robot.L1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.05 to 1.5 m"), std::string::npos) << msg;

  msg = refusal(write("missing.yaml", replaced("L1: 0.4", "")), {"robot."});
  EXPECT_NE(msg.find("missing key 'robot.L1'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing.yaml"), std::string::npos) << msg;

  msg = refusal(write("unknown.yaml", replaced("L1: 0.4", "L1: 0.3\n   L7: 1.0")), {"robot."});
  EXPECT_NE(msg.find("unknown key 'robot.L7'"), std::string::npos) << msg;

  msg = refusal(write("text.yaml", replaced("L1: 0.4", "L1: long")), {"robot."});
  EXPECT_NE(msg.find("robot.L1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a number"), std::string::npos) << msg;

  msg = refusal(write("broken.yaml", "%YAML:1.0\n---\nrobot: { L1: [0.3,\n"), {"robot."});
  EXPECT_NE(msg.find("broken.yaml"), std::string::npos) << msg;

  msg = refusal((dir_ / "nothere.yaml").string(), {"robot."});
  EXPECT_NE(msg.find("nothere.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;

  msg = refusal(write("nan.yaml", replaced("L1: 0.4", "L1: .nan")), {"robot."});
  EXPECT_NE(msg.find("robot.L1"), std::string::npos) << msg;
  EXPECT_EQ(refusal(write("ok.yaml", good), {"robot."}), "");
}

TEST(ParamOverride, KeyValueOverridesAreChecked) {
  ParamSet p;
  p.applyOverride("robot.L1=0.35");
  EXPECT_DOUBLE_EQ(p.get("robot.L1"), 0.35);
  p.applyOverride("far.law=thesis");
  EXPECT_EQ(p.getChoice("far.law"), "thesis");
  EXPECT_THROW(p.applyOverride("robot.L1"), ConfigError);
  EXPECT_THROW(p.applyOverride("robot.L9=1"), ConfigError);
  EXPECT_THROW(p.applyOverride("far.law=fastest"), ConfigError);
  EXPECT_THROW(p.applyOverride("camera.width=640.5"), ConfigError);
  EXPECT_EQ(p.modified(), (std::vector<std::string>{"robot.L1", "far.law"}));
}

}  // namespace
}  // namespace visgrasp
