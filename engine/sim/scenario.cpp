#include "sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>

#include "config/yaml_file.h"
#include "sim/render.h"
#include "visgrasp_paths.h"

namespace visgrasp {

namespace {

namespace fs = std::filesystem;

// Typed access to one section of the file, with messages naming file, key and reason.
class Section {
 public:
  Section(const cv::FileNode& node, std::string file, std::string name)
      : node_(node), file_(std::move(file)), name_(std::move(name)) {}
  bool has(const char* key) const { return !node_[key].empty(); }
  std::string where(const char* key) const { return file_ + ": " + name_ + "." + key; }

  double number(const char* key, double def, double lo, double hi) const {
    const cv::FileNode n = node_[key];
    if (n.empty()) return def;
    if (!n.isReal() && !n.isInt()) throw ConfigError(where(key) + " must be a number");
    const double v = n.real();
    if (!std::isfinite(v) || v < lo || v > hi)
      throw ConfigError(where(key) + " = " + std::to_string(v) + " is out of range (" +
                        std::to_string(lo) + " to " + std::to_string(hi) + ")");
    return v;
  }
  std::string text(const char* key, const std::string& def) const {
    const cv::FileNode n = node_[key];
    if (n.empty()) return def;
    if (!n.isString()) throw ConfigError(where(key) + " must be text");
    return n.string();
  }
  std::vector<double> numbers(const char* key, size_t min_count, size_t multiple) const {
    const cv::FileNode n = node_[key];
    std::vector<double> out;
    if (n.empty()) return out;
    if (!n.isSeq()) throw ConfigError(where(key) + " must be a list of numbers");
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!(*it).isReal() && !(*it).isInt())
        throw ConfigError(where(key) + " must be a list of numbers");
      out.push_back((*it).real());
      if (!std::isfinite(out.back())) throw ConfigError(where(key) + " holds a non-finite number");
    }
    if (out.size() < min_count || out.size() % multiple != 0)
      throw ConfigError(where(key) + " needs " + std::to_string(min_count) +
                        (multiple > 1 ? " or more numbers, in groups of " + std::to_string(multiple)
                                      : " numbers"));
    return out;
  }

 private:
  cv::FileNode node_;
  std::string file_, name_;
};

std::string resolveTargetFile(const std::string& scenario_path, const std::string& name) {
  const fs::path candidates[] = {fs::path(scenario_path).parent_path() / name, fs::path(name),
                                 fs::path(VISGRASP_RESOURCE_DIR) / "targets" / name};
  for (const auto& c : candidates)
    if (fs::exists(c)) return c.string();
  return name;
}

}  // namespace

PixelReading::PixelReading(const Scenario& s)
    : truth(s.camera),
      model(CameraModel::fromParams(s.params)),
      truth_lens(s.lens),
      model_lens(vision::DetectorConfig::fromParams(s.params).lens) {}

Eigen::Vector4d PixelReading::operator()(const Eigen::Vector4d& f) const {
  if (truth_lens.none() && model_lens.none() && truth == model) return f;
  Eigen::Vector4d out;
  for (int i = 0; i < 4; i += 2) {
    const cv::Point2d raw = vision::distortPoint(truth, truth_lens, {f[i], f[i + 1]});
    const cv::Point2d seen = vision::undistortPoint(model, model_lens, raw);
    out[i] = seen.x;
    out[i + 1] = seen.y;
  }
  return out;
}

void captureDesired(const Scenario& s, DesiredCapture& c, const std::string& where) {
  const RobotModel& robot = s.world.robot;  // the true robot holds the camera
  if (c.solve_arm) {
    const double y = s.world.target_start.center_w.y() + c.camera_height;
    const auto arm = armForCamera(robot, y, c.camera_tilt);
    if (!arm)
      throw ConfigError(where + ": the arm cannot hold the camera " + std::to_string(y) +
                        " m below the shoulder with tilt " + std::to_string(c.camera_tilt) +
                        " rad within its joint bounds (theta1 " + std::to_string(robot.theta1_min) +
                        " to " + std::to_string(robot.theta1_max) + " rad)");
    c.arm = *arm;
  }
  const Pose wMc = cameraInWorld(robot, BasePose{}, c.arm);
  TargetPlacement place = s.world.target_start;
  place.center_w.x() = wMc.t.x();
  place.center_w.z() = wMc.t.z() + c.distance;
  const TargetTruth truth = targetTruth(s.world.target, place, wMc, s.camera);
  const bool near = &c == &s.near;
  const CornerSet& box = near ? truth.near : truth.far;
  if (!truth.valid || !box.allVisible())
    throw ConfigError(where + ": the target is not fully in view when captured " +
                      std::to_string(c.distance) + " m ahead with theta1 " +
                      std::to_string(c.arm.theta1) + ", theta2 " + std::to_string(c.arm.theta2) +
                      " rad");
  c.features = PixelReading(s)(box.tlbr());
  c.depths = box.depths();
  c.tilt = jointReading(robot, s.world.reading ? *s.world.reading : robot, c.arm).tilt();
}

void applyWorld(Scenario& s) {
  const ParamSet& p = s.params;
  const RobotModel model = RobotModel::fromParams(p);
  RobotModel truth = model;
  truth.L1 *= 1 + p.get("world.L1_error");
  truth.L2 *= 1 + p.get("world.L2_error");
  truth.L3 *= 1 + p.get("world.L3_error");
  truth.wheel_radius *= 1 + p.get("world.wheel_radius_error");
  truth.wheel_base *= 1 + p.get("world.wheel_base_error");
  const double cpr = 1 + p.get("world.encoder_error");
  truth.wheel_encoder_cpr = std::max(16, int(std::lround(model.wheel_encoder_cpr * cpr)));
  truth.joint_encoder_cpr = std::max(16, int(std::lround(model.joint_encoder_cpr * cpr)));
  truth.mount_pitch = p.get("world.mount_pitch");
  truth.theta_x += p.get("world.mount_yaw");
  s.world.robot = truth;
  s.world.reading = model;
  s.camera = CameraModel::fromParams(p);
  s.camera.lx *= 1 + p.get("world.focal_error");
  s.camera.ly *= 1 + p.get("world.focal_error");
  s.camera.cx += p.get("world.principal_dx");
  s.camera.cy += p.get("world.principal_dy");
  s.lens = vision::DetectorConfig::fromParams(p).lens;
  s.lens.k1 += p.get("world.k1");
  s.lens.k2 += p.get("world.k2");
  s.world.target = s.target;
  s.world.target.diameter *= 1 + p.get("world.target_diameter_error");
  if (p.get("sim.frame_rate") > 0) s.frame_rate = p.get("sim.frame_rate");
}

void finalizeScenario(Scenario& s) {
  applyWorld(s);
  const ParamSet& p = s.params;
  // The photo textures are read now (once per path), so that a bad one stops the scenario here,
  // with its key and path, not the rendered camera later.
  for (const char* key : {"render.floor_texture", "render.wall_texture"})
    if (const std::string& photo = p.getText(key); !photo.empty()) PhotoTexture::load(photo, key);
  s.world.gripper.reach = p.get("sim.gripper_reach");
  s.world.gripper.drop = p.get("sim.gripper_drop");
  s.world.gripper.capture_radius = p.get("sim.capture_radius");
  if (s.far.enabled) captureDesired(s, s.far, s.path + ": desired.far");
  if (s.near.enabled) captureDesired(s, s.near, s.path + ": desired.near");
}

Scenario loadScenario(const std::string& path) {
  Scenario s;
  s.path = path;
  s.params.loadFile(path);  // parameter families (far., near., sim., robot. ...), checked
  cv::FileStorage file = openYamlFile(path);
  if (file["scenario"].empty()) throw ConfigError(path + ": missing section 'scenario'");
  if (file["target"].empty()) throw ConfigError(path + ": missing section 'target'");

  const Section sc(file["scenario"], path, "scenario");
  s.name = sc.text("name", fs::path(path).stem().string());
  s.description = sc.text("description", "");
  s.duration = sc.number("duration", 30.0, 0.1, 3600.0);
  s.frame_rate = sc.number("frame_rate", 30.0, 1.0, 1000.0);
  s.seed = static_cast<unsigned>(sc.number("seed", 1, 0, 4294967295.0));

  const Section start(file["robot_start"], path, "robot_start");
  s.world.start_base = {start.number("x", 0, -100, 100), start.number("z", 0, -100, 100),
                        start.number("heading", 0, -10, 10)};
  s.world.start_arm = {start.number("theta1", 0, -3.2, 3.2), start.number("theta2", 0, -3.2, 3.2)};

  const Section tg(file["target"], path, "target");
  const std::string spec_name = tg.text("spec", "default.yaml");
  const std::string spec_file = resolveTargetFile(path, spec_name);
  const int id = static_cast<int>(tg.number("id", -1, -1, 1e6));
  try {
    if (id < 0) {
      s.target = loadTargetSpec(spec_file);
    } else {
      const TargetFamily family = loadTargetFamily(spec_file);
      const TargetSpec* spec = family.find(id);
      if (!spec) throw ConfigError("no target with ID " + std::to_string(id) + " in " + spec_file);
      s.target = *spec;
    }
  } catch (const ConfigError& e) {
    throw ConfigError(tg.where("spec") + ": " + e.what());
  }
  const double floor_y = s.params.get("robot.shoulder_height");
  const double yaw = tg.number("yaw", 0.0, -10, 10);
  const auto pos = tg.numbers("position", 0, 1);
  if (!pos.empty() && pos.size() != 3)
    throw ConfigError(tg.where("position") + " needs three numbers [x, y, z] (m)");
  if (pos.empty() && !tg.has("table_height"))
    throw ConfigError(tg.where("position") + " is missing (or give position_xz and table_height)");
  if (!pos.empty()) {
    s.world.target_start.center_w = Eigen::Vector3d(pos[0], pos[1], pos[2]);
    s.world.target_start.yaw = yaw;
    s.support_y = pos[1] - s.target.referenceBelowCanTop() + s.target.can_height;
  } else {
    const auto xz = tg.numbers("position_xz", 2, 2);
    if (xz.size() != 2) throw ConfigError(tg.where("position_xz") + " needs two numbers [x, z]");
    s.support_y = floor_y - tg.number("table_height", 0, 0, 3);
    s.world.target_start = placeOnSupport(s.target, xz[0], xz[1], s.support_y, yaw);
  }
  if (s.support_y > floor_y + 1e-9)
    throw ConfigError(tg.where("position") + ": the can would stand below the floor (its bottom at " +
                      std::to_string(s.support_y) + " m, the floor at " + std::to_string(floor_y) +
                      " m, y down)");

  const std::string motion = tg.text("motion", "static");
  TargetMotion& m = s.world.motion;
  m.start_time = tg.number("start_time", 0, 0, 3600);
  if (motion == "static") {
    m.kind = TargetMotion::Kind::Static;
  } else if (motion == "velocity") {
    m.kind = TargetMotion::Kind::Velocity;
    const auto v = tg.numbers("velocity", 2, 2);
    if (v.size() != 2) throw ConfigError(tg.where("velocity") + " needs two numbers [vx, vz] (m/s)");
    m.velocity = {v[0], v[1]};
  } else if (motion == "path") {
    m.kind = TargetMotion::Kind::Path;
    const auto p = tg.numbers("path", 2, 2);
    if (p.empty()) throw ConfigError(tg.where("path") + " needs waypoints [x1, z1, x2, z2, ...]");
    for (size_t i = 0; i < p.size(); i += 2) m.path.emplace_back(p[i], p[i + 1]);
    m.speed = tg.number("speed", 0.05, 0, 5);
    m.loop = tg.text("loop", "false") == "true";
  } else {
    throw ConfigError(tg.where("motion") + " = '" + motion + "' must be static, velocity or path");
  }

  const cv::FileNode desired = file["desired"];
  if (desired.empty() || desired["far"].empty())
    throw ConfigError(path + ": missing section 'desired.far' (how the desired far features are "
                             "taken: distance, theta1, theta2)");
  auto readCapture = [&](const char* which, DesiredCapture& c) {
    if (desired[which].empty()) return;
    const Section d(desired[which], path, std::string("desired.") + which);
    c.enabled = true;
    c.distance = d.number("distance", 1.0, 0.05, 20.0);
    if (d.has("height") || d.has("tilt")) {
      // The camera `height` below the target's reference point (y down; 0 = level with the
      // pattern centre) with the given tilt: solve the arm (2.17) for it.
      c.camera_height = d.number("height", 0.0, -2.0, 2.0);
      c.camera_tilt = d.number("tilt", 0.0, -1.5, 1.5);
      c.solve_arm = true;
    } else {
      c.arm = {d.number("theta1", 0, -1.6, 1.6), d.number("theta2", 0, -3.2, 3.2)};
    }
  };
  readCapture("far", s.far);
  readCapture("near", s.near);
  finalizeScenario(s);
  return s;
}

}  // namespace visgrasp
