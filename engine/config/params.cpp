#include "config/params.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/core.hpp>

#include "config/param_tables.h"
#include "config/yaml_file.h"

namespace visgrasp {

namespace {

std::vector<ParamDef> buildTable() {
  std::vector<ParamDef> table;
  for (auto fragment : {robotParams, cameraParams, controlParams, simParams, renderParams,
                        visionParams, behaviorParams, linkParams}) {
    auto defs = fragment();
    table.insert(table.end(), defs.begin(), defs.end());
  }
  return table;
}

// Shortest text that reads back as the same double.
std::string formatNumber(double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

// Splits "a.b.c" into {"a","b","c"}.
std::vector<std::string> splitDots(const std::string& name) {
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  for (;;) {
    auto dot = name.find('.', start);
    parts.push_back(name.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

}  // namespace

const std::vector<ParamDef>& paramTable() {
  static const std::vector<ParamDef> table = buildTable();
  return table;
}

const ParamDef* findParam(std::string_view name) {
  for (const auto& def : paramTable())
    if (def.name == name) return &def;
  return nullptr;
}

std::string describeRange(const ParamDef& def) {
  switch (def.type) {
    case ParamType::Bool:
      return "true or false";
    case ParamType::Text:
      return "a file path, or empty";
    case ParamType::Choice: {
      std::string s = "one of";
      for (const auto& c : def.choices) s += " " + c;
      return s;
    }
    default: {
      std::string s = formatNumber(def.min) + " to " + formatNumber(def.max) +
                      (def.unit.empty() ? "" : " " + def.unit);
      if (!def.display_unit.empty()) {
        char buf[64];
        std::snprintf(buf, sizeof buf, " (%.6g to %.6g %s)", def.min * def.display_scale,
                      def.max * def.display_scale, def.display_unit.c_str());
        s += buf;
      }
      return s;
    }
  }
}

ParamSet::ParamSet() {
  for (const auto& def : paramTable()) values_[def.name] = def.def;
}

double ParamSet::get(std::string_view name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::out_of_range("undeclared parameter " + std::string(name));
  return it->second;
}

const std::string& ParamSet::getChoice(std::string_view name) const {
  const ParamDef* def = findParam(name);
  if (!def || def->type != ParamType::Choice)
    throw std::out_of_range("not a choice parameter: " + std::string(name));
  return def->choices.at(static_cast<size_t>(get(name)));
}

const std::string& ParamSet::getText(std::string_view name) const {
  static const std::string empty;
  const ParamDef* def = findParam(name);
  if (!def || def->type != ParamType::Text)
    throw std::out_of_range("not a text parameter: " + std::string(name));
  auto it = texts_.find(name);
  return it == texts_.end() ? empty : it->second;
}

void ParamSet::set(std::string_view name, double value, const std::string& where) {
  const ParamDef* def = findParam(name);
  if (!def) throw ConfigError(where + ": unknown parameter '" + std::string(name) + "'");
  const std::string key = where + ": " + def->name;
  if (!std::isfinite(value)) throw ConfigError(key + " is not a finite number");
  switch (def->type) {
    case ParamType::Text:
      throw ConfigError(key + " takes text (" + describeRange(*def) + "), not a number");
    case ParamType::Bool:
      if (value != 0.0 && value != 1.0) throw ConfigError(key + " must be true or false");
      break;
    case ParamType::Choice:
      if (value != std::floor(value) || value < 0 || value >= double(def->choices.size()))
        throw ConfigError(key + " must be " + describeRange(*def));
      break;
    case ParamType::Int:
      if (value != std::floor(value)) throw ConfigError(key + " must be a whole number");
      [[fallthrough]];
    case ParamType::Real:
      if (value < def->min || value > def->max)
        throw ConfigError(key + " = " + formatNumber(value) + " is out of range (allowed " +
                          describeRange(*def) + ")");
      break;
  }
  values_[def->name] = value;
}

void ParamSet::setFromText(std::string_view name, const std::string& text,
                           const std::string& where) {
  const ParamDef* def = findParam(name);
  if (!def) throw ConfigError(where + ": unknown parameter '" + std::string(name) + "'");
  const std::string key = where + ": " + def->name;
  if (def->type == ParamType::Text) {
    if (text.empty())
      texts_.erase(def->name);
    else
      texts_[def->name] = text;
    return;
  }
  if (def->type == ParamType::Choice) {
    auto it = std::find(def->choices.begin(), def->choices.end(), text);
    if (it == def->choices.end())
      throw ConfigError(key + " = '" + text + "' is not " + describeRange(*def));
    set(name, double(it - def->choices.begin()), where);
    return;
  }
  if (def->type == ParamType::Bool) {
    if (text == "true" || text == "1" || text == "on") return set(name, 1.0, where);
    if (text == "false" || text == "0" || text == "off") return set(name, 0.0, where);
    throw ConfigError(key + " = '" + text + "' must be true or false");
  }
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw ConfigError(key + " = '" + text + "' is not a number (allowed " + describeRange(*def) +
                      ")");
  set(name, v, where);
}

void ParamSet::applyOverride(const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--param " + assignment + ": expected KEY=VALUE");
  setFromText(assignment.substr(0, eq), assignment.substr(eq + 1), "--param");
}

std::vector<std::string> ParamSet::modified() const {
  std::vector<std::string> out;
  for (const auto& def : paramTable())
    if (values_.at(def.name) != def.def || texts_.count(def.name)) out.push_back(def.name);
  return out;
}

namespace {

// Recursively collects the leaves of a FileStorage map as dotted names.
void collectLeaves(const cv::FileNode& node, const std::string& prefix,
                   std::vector<std::pair<std::string, cv::FileNode>>& out) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    cv::FileNode child = *it;
    std::string name = prefix.empty() ? child.name() : prefix + "." + child.name();
    const bool opencv_matrix = child.isMap() && !child["rows"].empty() && !child["data"].empty();
    if (child.isMap() && !opencv_matrix) {
      collectLeaves(child, name, out);
    } else {
      out.emplace_back(name, child);
    }
  }
}

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// Keys a file may leave out even when their family is required: the lens distortion (absent:
// a pinhole camera, as every camera file before the distortion model).
bool isOptionalKey(const std::string& name) {
  for (const char* k : {"camera.k1", "camera.k2", "camera.p1", "camera.p2", "camera.k3"})
    if (name == k) return true;
  return false;
}

}  // namespace

void ParamSet::loadFile(const std::string& path,
                        const std::vector<std::string>& required_prefixes) {
  cv::FileStorage fs = openYamlFile(path);
  const std::string text = readTextFile(path);
  // Every problem of the file is listed, one per line, each where it is ("file:line: ...").
  std::vector<std::string> errors;
  auto at = [&](const std::string& key) {
    const int line = yamlKeyLine(text, key);
    return line > 0 ? path + ":" + std::to_string(line) : path;
  };
  ParamSet next = *this;
  std::vector<std::string> seen;
  std::vector<std::pair<std::string, cv::FileNode>> leaves;
  collectLeaves(fs.root(), "", leaves);

  // OpenCV calibration files: camera_matrix (3x3), image_width, image_height.
  bool opencv_calibration = false;
  for (auto& [name, node] : leaves) {
    if (name == "camera_matrix") {
      cv::Mat k;
      node >> k;
      if (k.rows != 3 || k.cols != 3)
        throw ConfigError(path + ": camera_matrix must be a 3x3 matrix");
      k.convertTo(k, CV_64F);
      next.set("camera.lx", k.at<double>(0, 0), path);
      next.set("camera.ly", k.at<double>(1, 1), path);
      next.set("camera.cx", k.at<double>(0, 2), path);
      next.set("camera.cy", k.at<double>(1, 2), path);
      seen.insert(seen.end(), {"camera.lx", "camera.ly", "camera.cx", "camera.cy"});
      opencv_calibration = true;
    }
  }
  // Their distortion_coefficients (k1 k2 p1 p2 [k3 ...]): OpenCV's lens model, up to k3 (the
  // rational and thin-prism terms are not supported: refused unless zero).
  for (auto& [name, node] : leaves) {
    if (!opencv_calibration || name != "distortion_coefficients") continue;
    cv::Mat d;
    node >> d;
    if (d.total() < 4 || (d.rows != 1 && d.cols != 1))
      throw ConfigError(path + ": distortion_coefficients must be a vector of 4 or more values");
    d = d.reshape(1, 1);
    d.convertTo(d, CV_64F);
    for (int i = 5; i < d.cols; ++i)
      if (d.at<double>(0, i) != 0)
        throw ConfigError(path + ": distortion_coefficients: only k1 k2 p1 p2 k3 are supported");
    const char* keys[5] = {"camera.k1", "camera.k2", "camera.p1", "camera.p2", "camera.k3"};
    for (int i = 0; i < std::min(5, d.cols); ++i) {
      next.set(keys[i], d.at<double>(0, i), path);
      seen.push_back(keys[i]);
    }
  }
  for (auto& [name, node] : leaves) {
    if (name == "camera_matrix" || name == "distortion_coefficients") continue;
    if (opencv_calibration) {
      // Keys OpenCV's calibration writes that we do not use are accepted and ignored.
      if (name == "image_width")
        name = "camera.width";
      else if (name == "image_height")
        name = "camera.height";
      else if (!startsWith(name, "camera."))
        continue;
    }
    const ParamDef* def = findParam(name);
    if (!def) {
      // A section that is not a parameter family of ours (e.g. a scenario's "robot_start") is the
      // caller's to read; only names inside declared families are checked.
      const auto family = name.substr(0, name.find('.'));
      bool declared_family = false;
      for (const auto& d : paramTable()) declared_family |= startsWith(d.name, family + ".");
      if (declared_family) errors.push_back(at(name) + ": unknown key '" + name + "'");
      continue;
    }
    seen.push_back(name);
    try {
      if (node.isString()) {
        next.setFromText(name, node.string(), at(name));
      } else if (def->type == ParamType::Choice && (node.isInt() || node.isReal())) {
        next.setFromText(name, formatNumber(node.real()), at(name));  // a choice as a number
      } else if (def->type == ParamType::Text && (node.isInt() || node.isReal())) {
        errors.push_back(at(name) + ": " + name + " takes text (" + describeRange(*def) + ")");
      } else if (node.isInt() || node.isReal()) {
        next.set(name, node.real(), at(name));
      } else {
        errors.push_back(at(name) + ": " + name + " must be a single value (allowed " +
                         describeRange(*def) + ")");
      }
    } catch (const ConfigError& e) {
      errors.push_back(e.what());
    }
  }
  for (const auto& def : paramTable()) {
    if (isOptionalKey(def.name)) continue;
    for (const auto& prefix : required_prefixes) {
      if (startsWith(def.name, prefix) &&
          std::find(seen.begin(), seen.end(), def.name) == seen.end())
        errors.push_back(path + ": missing key '" + def.name + "' (" + def.description +
                         ", allowed " + describeRange(def) + ")");
    }
  }
  if (!errors.empty()) {
    std::string all = errors.front();
    for (size_t i = 1; i < errors.size(); ++i) all += "\n" + errors[i];
    throw ConfigError(all);
  }
  *this = std::move(next);
}

void ParamSet::saveFile(const std::string& path, const std::vector<std::string>& prefixes) const {
  // Plain YAML that cv::FileStorage reads back: nested maps by the dotted names, each value
  // preceded by a comment line with its description, unit and allowed range.
  std::ofstream out(path);
  if (!out) throw ConfigError(path + ": cannot write");
  out << "%YAML:1.0\n---\n";
  std::vector<std::string> open;  // currently open map path
  for (const auto& def : paramTable()) {
    bool selected = prefixes.empty();
    for (const auto& p : prefixes) selected |= startsWith(def.name, p);
    if (!selected) continue;
    auto parts = splitDots(def.name);
    std::vector<std::string> dirs(parts.begin(), parts.end() - 1);
    size_t common = 0;
    while (common < open.size() && common < dirs.size() && open[common] == dirs[common]) ++common;
    open.resize(common);
    for (size_t i = common; i < dirs.size(); ++i) {
      out << std::string(3 * i, ' ') << dirs[i] << ":\n";
      open.push_back(dirs[i]);
    }
    const std::string indent(3 * dirs.size(), ' ');
    out << indent << "# " << def.description << " (" << describeRange(def) << ")\n";
    const double v = values_.at(def.name);
    out << indent << parts.back() << ": ";
    switch (def.type) {
      case ParamType::Choice:
        out << def.choices.at(size_t(v));
        break;
      case ParamType::Bool:
        out << (v != 0.0 ? "true" : "false");
        break;
      case ParamType::Text: {  // double-quoted, with \ and " escaped
        out << '"';
        for (char c : getText(def.name)) out << (c == '"' || c == '\\' ? "\\" : "") << c;
        out << '"';
        break;
      }
      default:
        out << formatNumber(v);
        break;
    }
    out << "\n";
  }
  if (!out) throw ConfigError(path + ": write failed");
}

}  // namespace visgrasp
