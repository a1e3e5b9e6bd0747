#include "vision/target_spec.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <set>

#include "config/params.h"

namespace visgrasp {

namespace {

constexpr double kPi = std::numbers::pi;

TargetSpec makeSpec(int id, const char* name, std::array<double, 5> bands_mm, int stripes) {
  TargetSpec s;
  s.id = id;
  s.name = name;
  for (int i = 0; i < 5; ++i) s.bands[i] = bands_mm[i] * 1e-3;
  s.stripe_count = stripes;
  return s;
}

// Measure of white stripe angle in [0, phi] for phi >= 0.
double stripeMeasure(const TargetSpec& s, double phi) {
  const double period = 2 * kPi / s.stripe_count;
  const double white = s.stripe_white_fraction * period;
  const double k = std::floor(phi / period);
  const double rem = phi - k * period;
  return k * white + std::clamp(rem - 0.5 * (period - white), 0.0, white);
}

// Fraction of [phi0, phi1] covered by stripes.
double stripeFraction(const TargetSpec& s, double phi0, double phi1) {
  if (phi1 <= phi0) return inStripe(s, phi0) ? 1.0 : 0.0;
  const double turn = 2 * kPi;
  const double shift = std::floor(phi0 / turn) * turn;  // keep both >= 0
  return (stripeMeasure(s, phi1 - shift) - stripeMeasure(s, phi0 - shift)) / (phi1 - phi0);
}

// Albedo of the rows at height h, given the stripe fraction for stripe rows.
double rowAlbedo(const TargetSpec& s, double h, double stripe_frac) {
  const double H = s.patternHeight();
  if (h < -s.pattern_top || h > s.can_height - s.pattern_top) return 0.0;  // off the can
  if (h < -s.quiet || h > H + s.quiet) return s.can_albedo;
  if (h < 0 || h >= H) return 1.0;  // quiet zone
  const int band = bandAt(s, h);
  if (band == 1 || band == 3) return 1.0;
  if (band == 2 && h >= s.bandTop(2) + s.stripe_margin && h < s.bandBottom(2) - s.stripe_margin)
    return stripe_frac;
  return 0.0;
}

double readMm(const cv::FileNode& node, const std::string& key, const std::string& where,
              bool required, double fallback_m) {
  const cv::FileNode v = node[key];
  if (v.empty()) {
    if (required) throw ConfigError(where + ": missing key '" + key + "'");
    return fallback_m;
  }
  if (!v.isReal() && !v.isInt())
    throw ConfigError(where + ": key '" + key + "' must be a number (millimetres)");
  return v.real() * 1e-3;
}

double readNumber(const cv::FileNode& node, const std::string& key, const std::string& where,
                  bool required, double fallback) {
  const cv::FileNode v = node[key];
  if (v.empty()) {
    if (required) throw ConfigError(where + ": missing key '" + key + "'");
    return fallback;
  }
  if (!v.isReal() && !v.isInt()) throw ConfigError(where + ": key '" + key + "' must be a number");
  return v.real();
}

TargetSpec readSpec(const cv::FileNode& node, const std::string& where) {
  if (!node.isMap()) throw ConfigError(where + ": a target must be a map of keys");
  static const std::set<std::string> known = {
      "id",        "name",     "diameter_mm",  "can_height_mm",         "pattern_top_mm",
      "quiet_mm",  "bands_mm", "stripe_count", "stripe_white_fraction", "stripe_margin_mm",
      "can_albedo"};
  for (const auto& key : node.keys())
    if (!known.count(key)) throw ConfigError(where + ": unknown key '" + key + "'");
  TargetSpec s;
  const double id = readNumber(node, "id", where, true, 0);
  if (id != std::floor(id) || id < 0 || id > 1000)
    throw ConfigError(where + ": key 'id' must be an integer 0..1000");
  s.id = static_cast<int>(id);
  const std::string w = where + " (target id " + std::to_string(s.id) + ")";
  if (!node["name"].empty()) {
    if (!node["name"].isString()) throw ConfigError(w + ": key 'name' must be a string");
    s.name = node["name"].string();
  } else {
    s.name = "target" + std::to_string(s.id);
  }
  s.diameter = readMm(node, "diameter_mm", w, true, 0);
  s.can_height = readMm(node, "can_height_mm", w, false, s.can_height);
  s.pattern_top = readMm(node, "pattern_top_mm", w, false, s.pattern_top);
  s.quiet = readMm(node, "quiet_mm", w, false, s.quiet);
  const cv::FileNode bands = node["bands_mm"];
  if (bands.empty()) throw ConfigError(w + ": missing key 'bands_mm'");
  if (!bands.isSeq() || bands.size() != 5)
    throw ConfigError(w + ": key 'bands_mm' must be a list of 5 heights [V1, V2, V3, V4, V5]");
  for (int i = 0; i < 5; ++i) {
    const cv::FileNode b = bands[i];
    if (!b.isReal() && !b.isInt())
      throw ConfigError(w + ": key 'bands_mm' entry " + std::to_string(i + 1) + " not a number");
    s.bands[i] = b.real() * 1e-3;
  }
  const double count = readNumber(node, "stripe_count", w, true, 0);
  if (count != std::floor(count)) throw ConfigError(w + ": key 'stripe_count' must be an integer");
  s.stripe_count = static_cast<int>(count);
  s.stripe_white_fraction = readNumber(node, "stripe_white_fraction", w, true, 0);
  s.stripe_margin = readMm(node, "stripe_margin_mm", w, true, 0);
  s.can_albedo = readNumber(node, "can_albedo", w, false, s.can_albedo);
  validateTargetSpec(s, w);
  return s;
}

cv::FileStorage openTargetFile(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_AUTO))
      throw ConfigError(path + ": cannot open target file (missing or unreadable)");
  } catch (const cv::Exception& e) {
    throw ConfigError(path + ": not a valid YAML target file (" + e.msg + ")");
  }
  return fs;
}

}  // namespace

double TargetSpec::circumference() const {
  return kPi * diameter;
}

double TargetSpec::patternHeight() const {
  return bands[0] + bands[1] + bands[2] + bands[3] + bands[4];
}

double TargetSpec::bandTop(int band) const {
  double h = 0;
  for (int i = 0; i < band && i < 5; ++i) h += bands[i];
  return h;
}

double TargetSpec::codeTop() const {
  return (bands[0] + bands[1]) / (bands[0] + bands[1] + bands[2] + bands[3]);
}

double TargetSpec::codeBottom() const {
  return (bands[3] + bands[4]) / (bands[1] + bands[2] + bands[3] + bands[4]);
}

const TargetSpec* TargetFamily::find(int id) const {
  for (const auto& t : targets)
    if (t.id == id) return &t;
  return nullptr;
}

TargetSpec defaultTargetSpec() {
  return makeSpec(0, "default", {14, 14, 44, 14, 14}, 12);
}

TargetFamily defaultTargetFamily() {
  return TargetFamily{{defaultTargetSpec(), makeSpec(1, "id1", {14, 26, 32, 14, 14}, 8),
                       makeSpec(2, "id2", {14, 14, 32, 26, 14}, 16),
                       makeSpec(3, "id3", {14, 26, 20, 26, 14}, 10)}};
}

void validateTargetSpec(const TargetSpec& s, const std::string& where) {
  auto fail = [&](const std::string& key, const std::string& why) {
    throw ConfigError(where + ": key '" + key + "' " + why);
  };
  if (!(s.diameter >= 0.005 && s.diameter <= 1.0)) fail("diameter_mm", "must be 5 to 1000 mm");
  for (int i = 0; i < 5; ++i)
    if (!(s.bands[i] >= 0.001 && s.bands[i] <= 1.0))
      fail("bands_mm", "V" + std::to_string(i + 1) + " must be 1 to 1000 mm");
  if (std::abs(s.bands[0] - s.bands[4]) > 1e-9) fail("bands_mm", "needs V1 == V5 (thesis 3.2)");
  if (s.stripe_count < 3 || s.stripe_count > 64) fail("stripe_count", "must be 3 to 64");
  if (!(s.stripe_white_fraction >= 0.1 && s.stripe_white_fraction <= 0.9))
    fail("stripe_white_fraction", "must be 0.1 to 0.9");
  if (!(s.stripe_margin >= 0 && 2 * s.stripe_margin < 0.8 * s.bands[2]))
    fail("stripe_margin_mm", "must be >= 0 and leave at least 20 % of V3 for the stripes");
  if (!(s.quiet >= 0 && s.quiet <= s.pattern_top + 1e-12))
    fail("quiet_mm", "must be >= 0 and fit between the can's rim and V1 (<= pattern_top_mm)");
  if (!(s.pattern_top >= 0)) fail("pattern_top_mm", "must be >= 0");
  if (!(s.can_height >= s.pattern_top + s.patternHeight() + s.quiet - 1e-12))
    fail("can_height_mm", "too small for pattern_top_mm + the pattern + quiet_mm");
  if (!(s.can_albedo >= 0 && s.can_albedo <= 1)) fail("can_albedo", "must be 0 to 1");
}

TargetSpec loadTargetSpec(const std::string& path) {
  cv::FileStorage fs = openTargetFile(path);
  const cv::FileNode single = fs["target"];
  if (!single.empty()) return readSpec(single, path);
  const cv::FileNode list = fs["targets"];
  if (list.isSeq() && list.size() > 0) return readSpec(list[0], path);
  throw ConfigError(path + ": missing key 'target' (or a non-empty 'targets' list)");
}

TargetFamily loadTargetFamily(const std::string& path) {
  cv::FileStorage fs = openTargetFile(path);
  TargetFamily family;
  const cv::FileNode single = fs["target"];
  const cv::FileNode list = fs["targets"];
  if (!single.empty()) family.targets.push_back(readSpec(single, path));
  if (!list.empty()) {
    if (!list.isSeq()) throw ConfigError(path + ": key 'targets' must be a list of targets");
    for (const auto& node : list) family.targets.push_back(readSpec(node, path));
  }
  if (family.targets.empty())
    throw ConfigError(path + ": missing key 'target' (or a non-empty 'targets' list)");
  for (size_t i = 0; i < family.targets.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      const auto& a = family.targets[i];
      const auto& b = family.targets[j];
      const std::string pair = "targets " + std::to_string(b.id) + " and " + std::to_string(a.id);
      if (a.id == b.id) throw ConfigError(path + ": key 'id' " + std::to_string(a.id) + " repeats");
      if (std::hypot(a.codeTop() - b.codeTop(), a.codeBottom() - b.codeBottom()) < 0.08)
        throw ConfigError(path + ": key 'bands_mm' of " + pair +
                          " too alike (far codes need a distance >= 0.08, see docs/target.md)");
      const double r = double(std::max(a.stripe_count, b.stripe_count)) /
                       std::min(a.stripe_count, b.stripe_count);
      if (r < 1.15)
        throw ConfigError(path + ": key 'stripe_count' of " + pair +
                          " too alike (counts must differ by >= 15 %)");
    }
  }
  return family;
}

void saveTargetSpec(const TargetSpec& s, const std::string& path) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
  if (!fs.isOpened()) throw ConfigError(path + ": cannot write target file");
  fs << "target"
     << "{";
  fs << "id" << s.id << "name" << s.name << "diameter_mm" << s.diameter * 1e3;
  fs << "can_height_mm" << s.can_height * 1e3 << "pattern_top_mm" << s.pattern_top * 1e3;
  fs << "quiet_mm" << s.quiet * 1e3 << "bands_mm"
     << "[";
  for (double b : s.bands) fs << b * 1e3;
  fs << "]";
  fs << "stripe_count" << s.stripe_count << "stripe_white_fraction" << s.stripe_white_fraction;
  fs << "stripe_margin_mm" << s.stripe_margin * 1e3 << "can_albedo" << s.can_albedo;
  fs << "}";
}

int bandAt(const TargetSpec& s, double h) {
  if (h < 0) return -1;
  double top = 0;
  for (int i = 0; i < 5; ++i) {
    top += s.bands[i];
    if (h < top) return i;
  }
  return 5;
}

bool inStripe(const TargetSpec& s, double phi) {
  const double period = 2 * kPi / s.stripe_count;
  double rem = std::fmod(phi, period);
  if (rem < 0) rem += period;
  return std::abs(rem - 0.5 * period) < 0.5 * s.stripe_white_fraction * period;
}

double targetAlbedo(const TargetSpec& s, double h, double phi) {
  return rowAlbedo(s, h, inStripe(s, phi) ? 1.0 : 0.0);
}

std::array<double, 12> albedoBreakpoints(const TargetSpec& s) {
  std::array<double, 12> cuts = {-s.pattern_top,
                                 s.can_height - s.pattern_top,
                                 -s.quiet,
                                 s.patternHeight() + s.quiet,
                                 s.bandTop(2) + s.stripe_margin,
                                 s.bandBottom(2) - s.stripe_margin};
  for (int i = 0; i <= 5; ++i) cuts[size_t(6 + i)] = s.bandTop(i);
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

double targetAlbedoBox(const TargetSpec& s, double h0, double h1, double phi0, double phi1,
                       const std::array<double, 12>* cuts) {
  if (h1 < h0) std::swap(h0, h1);
  if (phi1 < phi0) std::swap(phi0, phi1);
  const double frac = stripeFraction(s, phi0, phi1);
  if (h1 - h0 <= 0) return rowAlbedo(s, h0, frac);
  // The pieces of [h0, h1] between breakpoints, in ascending order.
  double sum = 0, lo = h0;
  for (const double c : cuts ? *cuts : albedoBreakpoints(s)) {
    if (c <= lo) continue;
    if (c >= h1) break;
    sum += (c - lo) * rowAlbedo(s, 0.5 * (lo + c), frac);
    lo = c;
  }
  sum += (h1 - lo) * rowAlbedo(s, 0.5 * (lo + h1), frac);
  return sum / (h1 - h0);
}

}  // namespace visgrasp
