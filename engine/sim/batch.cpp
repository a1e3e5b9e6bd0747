#include "sim/batch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <random>

namespace visgrasp {

namespace {
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * double(v.size() - 1);
  const size_t i = size_t(std::floor(pos));
  const double f = pos - double(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}
}  // namespace

const char* mismatchName(Mismatch m) {
  switch (m) {
    case Mismatch::None:
      return "none";
    case Mismatch::Realistic:
      return "realistic";
    case Mismatch::Harsh:
      return "harsh";
  }
  return "?";
}

const std::vector<std::string>& mismatchKeys() {
  static const std::vector<std::string> keys = {
      "world.focal_error", "world.principal_dx", "world.principal_dy", "world.L1_error",
      "world.L2_error",    "world.L3_error",     "world.mount_pitch",  "world.latency",
      "world.frame_drop",  "sim.frame_rate",     "behavior.latency"};
  return keys;
}

const std::vector<std::string>& lookKeys() {
  static const std::vector<std::string> keys = {
      "render.floor_texture",  "render.floor_texture_width", "render.wall_texture",
      "render.wall_texture_width", "render.light_azimuth",  "render.light_elevation",
      "render.light_ambient",  "render.light_diffuse",       "render.gloss_metal",
      "render.gloss_print"};
  return keys;
}

bool drawnByBatch(const std::string& key, const BatchOptions& o) {
  auto in = [&](const std::vector<std::string>& keys) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
  };
  return (o.mismatch != Mismatch::None && key != "behavior.latency" && in(mismatchKeys())) ||
         (o.lookLevel() != Mismatch::None && in(lookKeys()));
}

const std::vector<std::string>& lookPhotos() {
  static const std::vector<std::string> photos = [] {
    // Real photographs and video frames of Debian's visp-images-data (scripts/install-deps).
    const std::string dir = "/usr/share/visp-images-data/ViSP-images/";
    std::vector<std::string> found;
    for (const char* f :
         {"Klimt/Klimt.png", "Solvay/Solvay_conference_1927_Version2_1024x705.png",
          "mbt-depth/castel/chateau.ppm", "mbt/cube.ppm", "mbt/cube/image0001.pgm",
          "mbt-depth/castel/castel/image_0001.pgm", "cube/image.0000.pgm",
          "mire-2/image.0001.pgm", "ellipse-1/image.0001.pgm", "line/image.0001.pgm",
          "calibration/grid36-01.pgm", "mbt-depth/Castle-simu/Images/Image_0001.pgm"}) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(dir + f, ec)) found.push_back(dir + f);
    }
    return found;
  }();
  return photos;
}

namespace {
// Draws run i's true world into its parameters (from a stream of its own): the mismatch m, then
// the look. The mismatch's draws are taken whenever anything is drawn, so a look draws the same
// at every mismatch and the world the same at every look.
void drawWorld(Scenario& s, Mismatch m, Mismatch look, std::mt19937& rng) {
  if (m == Mismatch::None && look == Mismatch::None) return;
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::array<double, 8> u;
  for (double& x : u) x = U(rng);
  ParamSet& p = s.params;
  if (m != Mismatch::None) {
    const double k = m == Mismatch::Harsh ? 2.0 : 1.0;
    const double fps = m == Mismatch::Harsh ? 7.5 : 30.0;
    const char* why = "--mismatch";
    p.set("world.focal_error", 0.05 * k * u[0], why);
    p.set("world.principal_dx", 10.0 * k * u[1], why);
    p.set("world.principal_dy", 10.0 * k * u[2], why);
    p.set("world.L1_error", 0.02 * k * u[3], why);
    p.set("world.L2_error", 0.02 * k * u[4], why);
    p.set("world.L3_error", 0.02 * k * u[5], why);
    p.set("world.mount_pitch", 2.0 * k * M_PI / 180 * u[6], why);
    const double ticks = k * (2.0 + u[7]);  // 1-3 ticks, harsh 2-6
    p.set("sim.frame_rate", fps, why);
    p.set("world.latency", ticks / fps, why);
    p.set("behavior.latency", 2.0 * k / fps, why);  // the middle of the range, as measured
    p.set("world.frame_drop", 0.05 * k, why);
  }
  if (look == Mismatch::None) return;
  // The look: photos on the floor and the wall, the light from any side (harsh: grazing), its
  // share of the light (the rest ambient: harsh leaves the can's far side at a tenth of its lit
  // side), highlights on the aluminium and the print.
  const char* why = "--look";
  const std::vector<std::string>& photos = lookPhotos();
  auto photo = [&](const char* key, double lo, double hi) {
    const size_t pick = size_t(std::floor(0.5 * (U(rng) + 1) * double(photos.size())));
    const double width = lo + (hi - lo) * 0.5 * (U(rng) + 1);
    if (photos.empty()) return;
    p.setFromText(key, photos[std::min(pick, photos.size() - 1)], why);
    p.set(std::string(key) + "_width", width, why);
  };
  photo("render.floor_texture", 1.0, 3.0);
  photo("render.wall_texture", 1.5, 4.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * 0.5 * (U(rng) + 1); };
  p.set("render.light_azimuth", M_PI * U(rng), why);
  const double deg = M_PI / 180;
  p.set("render.light_elevation", look == Mismatch::Harsh ? in(5, 35) * deg : in(20, 70) * deg,
        why);
  const double diffuse = look == Mismatch::Harsh ? in(0.75, 0.92) : in(0.45, 0.75);
  p.set("render.light_diffuse", diffuse, why);
  p.set("render.light_ambient", 1 - diffuse, why);
  p.set("render.gloss_metal", look == Mismatch::Harsh ? in(0.5, 2.0) : in(0.2, 1.0), why);
  p.set("render.gloss_print", look == Mismatch::Harsh ? in(0.1, 0.4) : in(0.0, 0.15), why);
}
}  // namespace

std::vector<Scenario> makeBatch(const Scenario& base, const BatchOptions& o) {
  for (const std::string& a : o.params)
    if (drawnByBatch(a.substr(0, a.find('=')), o))
      throw ConfigError("--param " + a + ": --mismatch " + mismatchName(o.mismatch) +
                        " --look " + mismatchName(o.lookLevel()) +
                        " draws it per run (the true world); set it with --mismatch none "
                        "--look none, or for one run with --run I");
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * U(rng); };
  const double floor_y = base.world.robot.shoulder_height;
  std::vector<Scenario> out;
  out.reserve(size_t(o.count));
  for (int draw = 0; int(out.size()) < o.count && draw < 10 * o.count; ++draw) {
    const int i = int(out.size());
    Scenario s = base;
    s.name = base.name + "-batch-" + std::to_string(i);
    s.seed = o.seed * 100003u + unsigned(draw);
    std::mt19937 world_rng(s.seed ^ 0x5bd1e995u);
    drawWorld(s, o.mismatch, o.lookLevel(), world_rng);
    for (const std::string& a : o.params) s.params.applyOverride(a);  // the operator's, not drawn
    applyWorld(s);  // the true robot and camera for the placement below
    const RobotModel& robot = s.world.robot;
    const TargetSpec& spec = s.world.target;
    // A table the arm can reach: the camera level with the pattern centre at the grasp.
    double table = 0, centre_y = 0;
    for (int tries = 0; tries < 100; ++tries) {
      table = in(0.0, floor_y - 0.05);
      centre_y = floor_y - table - spec.can_height + spec.referenceBelowCanTop();
      if (armForCamera(robot, centre_y, 0.0)) break;
    }
    if (!armForCamera(robot, centre_y, 0.0)) continue;
    s.world.start_base = {};
    s.support_y = floor_y - table;
    // The arm anywhere over its range, the target ahead of the camera at a distance and bearing,
    // wholly in view over the table top.
    const double d = in(o.min_distance, o.max_distance);
    const double bearing = in(-o.max_bearing, o.max_bearing);
    const double yaw = in(-M_PI, M_PI);
    bool in_view = false;
    for (int tries = 0; tries < 200 && !in_view; ++tries) {
      s.world.start_arm = {in(robot.theta1_min, robot.theta1_max),
                           in(robot.theta2_min, robot.theta2_max)};
      const Pose wMc = cameraInWorld(robot, s.world.start_base, s.world.start_arm);
      const double x = wMc.t.x() + d * std::sin(bearing), z = wMc.t.z() + d * std::cos(bearing);
      s.world.target_start = placeOnSupport(spec, x, z, s.support_y, yaw);
      const TargetTruth t = targetTruth(spec, s.world.target_start, wMc, s.camera);
      // Above the table top (y down): from below it the top hides the can.
      in_view = t.valid && t.far.allVisible() && wMc.t.y() < s.support_y - 0.02;
    }
    if (!in_view) continue;
    s.world.motion = {};
    if (U(rng) < o.moving_share) {
      s.world.motion.kind = TargetMotion::Kind::Velocity;
      const double speed = in(0.01, 0.03) * (U(rng) < 0.5 ? -1 : 1);
      s.world.motion.velocity = {speed * std::cos(bearing), -speed * std::sin(bearing)};  // sideways
    }
    s.far.enabled = s.near.enabled = true;
    s.far.solve_arm = s.near.solve_arm = true;
    s.far.camera_height = s.near.camera_height = 0.0;
    s.far.camera_tilt = s.near.camera_tilt = 0.0;
    s.far.distance = 0.30;
    s.near.distance = 0.15;
    s.duration = std::max(30.0, d / robot.v_max * 3 + 15);
    try {
      finalizeScenario(s);
    } catch (const ConfigError&) {
      continue;  // a draw whose goal is out of view: draw again (counts stay deterministic)
    }
    out.push_back(std::move(s));
  }
  return out;
}

LawStats summarizeBatch(const std::string& law, const std::vector<BatchRun>& runs) {
  LawStats st;
  st.law = law;
  std::vector<double> times, overshoots;
  for (const auto& r : runs) {
    ++st.runs;
    const bool ok = r.summary.outcome == "grasped";
    (r.moving ? st.moving_runs : st.static_runs)++;
    if (ok) {
      ++st.grasped;
      (r.moving ? st.moving_grasped : st.static_grasped)++;
      times.push_back(r.summary.time_to_grasp);
    } else {
      st.failures[r.summary.outcome]++;
    }
    overshoots.push_back(r.summary.max_overshoot);
  }
  st.median_time_to_grasp = quantile(times, 0.5);
  st.p95_time_to_grasp = quantile(times, 0.95);
  st.median_overshoot = quantile(overshoots, 0.5);
  st.max_overshoot = overshoots.empty() ? NAN : *std::max_element(overshoots.begin(), overshoots.end());
  return st;
}

}  // namespace visgrasp
