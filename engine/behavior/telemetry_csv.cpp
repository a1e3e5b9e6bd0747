#include "behavior/telemetry_csv.h"

#include <charconv>
#include <sstream>

#include "config/params.h"

namespace visgrasp {

namespace {

const char* const kColumns[] = {
    "time[s]", "frame", "behavior", "status", "far_found", "near_found",
    "far_u1[px]", "far_v1[px]", "far_u2[px]", "far_v2[px]",
    "near_u1[px]", "near_v1[px]", "near_u2[px]", "near_v2[px]",
    "f_u1[px]", "f_v1[px]", "f_u2[px]", "f_v2[px]",
    "fd_u1[px]", "fd_v1[px]", "fd_u2[px]", "fd_v2[px]",
    "depth_est1[m]", "depth_est2[m]", "depth_true1[m]", "depth_true2[m]",
    "v_B[m/s]", "w_B[rad/s]", "dtheta1[rad/s]", "dtheta2[rad/s]",
    "theta1[rad]", "theta2[rad]", "tilt[rad]", "tilt_desired[rad]",
    "base_x[m]", "base_z[m]", "base_heading[rad]", "target_distance[m]",
    "cond", "damping[px]", "error_norm1[px]"};
constexpr int kColumnCount = sizeof(kColumns) / sizeof(kColumns[0]);

void num(std::string& s, double v) {
  s += ',';
  if (std::isnan(v)) return;  // empty field = not available
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec == std::errc()) s.append(buf, end);
}

Behavior behaviorFromName(const std::string& n) {
  for (int b = 0; b <= int(Behavior::Done); ++b)
    if (n == behaviorName(Behavior(b))) return Behavior(b);
  throw std::invalid_argument("unknown behaviour '" + n + "'");
}
ControlStatus statusFromName(const std::string& n) {
  for (int s = 0; s <= int(ControlStatus::Ok); ++s)
    if (n == statusName(ControlStatus(s))) return ControlStatus(s);
  throw std::invalid_argument("unknown status '" + n + "'");
}

}  // namespace

const std::string& telemetryHeader() {
  static const std::string header = [] {
    std::string h;
    for (int i = 0; i < kColumnCount; ++i) h += (i ? "," : "") + std::string(kColumns[i]);
    return h;
  }();
  return header;
}

std::string telemetryRow(const TickRecord& r) {
  std::string s;
  s.reserve(512);
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, r.time);
  s.append(buf, ec == std::errc() ? end : buf);
  s += ',' + std::to_string(r.frame) + ',' + behaviorName(r.behavior) + ',' + statusName(r.status) +
       ',' + (r.far_found ? "1" : "0") + ',' + (r.near_found ? "1" : "0");
  for (int i = 0; i < 4; ++i) num(s, r.far[i]);
  for (int i = 0; i < 4; ++i) num(s, r.near[i]);
  for (int i = 0; i < 4; ++i) num(s, r.features[i]);
  for (int i = 0; i < 4; ++i) num(s, r.desired[i]);
  for (int i = 0; i < 2; ++i) num(s, r.depth_est[i]);
  for (int i = 0; i < 2; ++i) num(s, r.depth_true[i]);
  for (int i = 0; i < 4; ++i) num(s, r.u[i]);
  num(s, r.arm.theta1);
  num(s, r.arm.theta2);
  num(s, r.arm.tilt());
  num(s, r.tilt_desired);
  num(s, r.base.x);
  num(s, r.base.z);
  num(s, r.base.heading);
  num(s, r.target_distance);
  num(s, r.cond);
  num(s, r.damping);
  num(s, r.error_norm1);
  return s;
}

TelemetryWriter::TelemetryWriter(const std::string& path) : path_(path), out_(path) {
  if (!out_) throw ConfigError(path + ": cannot write telemetry");
  out_ << telemetryHeader() << '\n' << std::flush;
}

void TelemetryWriter::write(const TickRecord& r) { out_ << telemetryRow(r) << '\n' << std::flush; }

std::vector<TickRecord> readTelemetry(const std::string& path, int* truncated) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open telemetry");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  std::vector<TickRecord> rows;
  if (truncated) *truncated = 0;
  size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    const bool complete = nl != std::string::npos;
    const std::string line = text.substr(pos, complete ? nl - pos : std::string::npos);
    pos = complete ? nl + 1 : text.size();
    ++line_no;
    if (line_no == 1) {
      if (line != telemetryHeader())
        throw ConfigError(path + ":1: not a visgrasp telemetry header");
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.emplace_back();
    if (!complete || int(f.size()) != kColumnCount) {
      if (!complete || pos >= text.size()) {  // the last row, cut short by a crash or a kill
        if (truncated) ++*truncated;
        break;
      }
      throw ConfigError(path + ":" + std::to_string(line_no) + ": expected " +
                        std::to_string(kColumnCount) + " fields, found " + std::to_string(f.size()));
    }
    try {
      size_t k = 0;
      auto d = [&]() { const std::string& c = f[k++]; return c.empty() ? NAN : std::stod(c); };
      TickRecord r;
      r.time = d();
      r.frame = std::stol(f[k++]);
      r.behavior = behaviorFromName(f[k++]);
      r.status = statusFromName(f[k++]);
      r.far_found = f[k++] == "1";
      r.near_found = f[k++] == "1";
      for (int i = 0; i < 4; ++i) r.far[i] = d();
      for (int i = 0; i < 4; ++i) r.near[i] = d();
      for (int i = 0; i < 4; ++i) r.features[i] = d();
      for (int i = 0; i < 4; ++i) r.desired[i] = d();
      for (int i = 0; i < 2; ++i) r.depth_est[i] = d();
      for (int i = 0; i < 2; ++i) r.depth_true[i] = d();
      for (int i = 0; i < 4; ++i) r.u[i] = d();
      r.arm.theta1 = d();
      r.arm.theta2 = d();
      d();  // tilt: derived
      r.tilt_desired = d();
      r.base.x = d();
      r.base.z = d();
      r.base.heading = d();
      r.target_distance = d();
      r.cond = d();
      r.damping = d();
      r.error_norm1 = d();
      rows.push_back(r);
    } catch (const std::exception& e) {
      throw ConfigError(path + ":" + std::to_string(line_no) + ": " + e.what());
    }
  }
  return rows;
}

}  // namespace visgrasp
