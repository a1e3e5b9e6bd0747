#pragma once
// The parameter table: every tunable of visgrasp declared once (name, type, unit, default,
// range, description). Config loaders, the CLI's --param and the GUI's tuning widgets all read it.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace visgrasp {

enum class ParamType { Real, Int, Bool, Choice, Text };

struct ParamDef {
  std::string name;         // dotted key, e.g. "robot.L1"; the YAML nesting follows the dots
  ParamType type = ParamType::Real;
  std::string unit;         // SI unit as stored ("m", "rad", "1/s", "px", "" for none)
  double def = 0.0;         // default (Choice: index into choices; Bool: 0 or 1; Text: 0, the
                            // default text is empty)
  double min = 0.0;         // allowed range, inclusive
  double max = 0.0;
  std::string description;  // one line, shown as a tooltip and in docs/parameters.md
  std::vector<std::string> choices = {};  // Choice only
  std::string display_unit = {};          // GUI unit where people think in another ("deg", "cm")
  double display_scale = 1.0;             // display value = stored value * display_scale
};

// Setup errors (bad file, unknown key, out of range): what, where, and the allowed values.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The table of every declared parameter, in declaration order.
const std::vector<ParamDef>& paramTable();
const ParamDef* findParam(std::string_view name);

// A full set of parameter values (every declared parameter has one). Copyable value type.
class ParamSet {
 public:
  ParamSet();  // all defaults

  double get(std::string_view name) const;  // throws std::out_of_range for an undeclared name
                                            // (a Text parameter reads 0: use getText)
  int getInt(std::string_view name) const { return static_cast<int>(get(name)); }
  bool getBool(std::string_view name) const { return get(name) != 0.0; }
  const std::string& getChoice(std::string_view name) const;
  const std::string& getText(std::string_view name) const;  // Text parameters (e.g. a file path)

  // Sets a value after checking type and range; throws ConfigError naming `where` and the key
  // (a Text parameter takes only text: setFromText).
  void set(std::string_view name, double value, const std::string& where = "set");
  // Parses text ("0.3", "true", "dls", "30deg" is NOT accepted: SI only) and sets it.
  void setFromText(std::string_view name, const std::string& text, const std::string& where);
  // "KEY=VALUE" as given to --param.
  void applyOverride(const std::string& assignment);

  // Names whose value differs from the default.
  std::vector<std::string> modified() const;
  bool operator==(const ParamSet& other) const {
    return values_ == other.values_ && texts_ == other.texts_;
  }

  // Reads a YAML file (cv::FileStorage). Every key found must be declared and in range; every
  // parameter whose name starts with one of `required_prefixes` must be present. Also accepts
  // OpenCV calibration files (camera_matrix, image_width, image_height) for camera.* keys.
  void loadFile(const std::string& path, const std::vector<std::string>& required_prefixes = {});
  // Writes the parameters under `prefixes` (all when empty) as YAML.
  void saveFile(const std::string& path, const std::vector<std::string>& prefixes = {}) const;

 private:
  std::map<std::string, double, std::less<>> values_;
  std::map<std::string, std::string, std::less<>> texts_;  // Text parameters (absent: empty)
};

// "lo..hi unit" (or the choices) for messages and tooltips.
std::string describeRange(const ParamDef& def);

}  // namespace visgrasp
