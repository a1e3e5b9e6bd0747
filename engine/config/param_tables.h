#pragma once
// Table fragments, one per module; params.cpp concatenates them into paramTable().
#include <numbers>
#include <string>
#include <vector>

#include "config/params.h"

namespace visgrasp {

// Builders for table entries.
constexpr double kDeg = std::numbers::pi / 180.0;

inline ParamDef real(std::string name, std::string unit, double def, double lo, double hi,
              std::string description, std::string display_unit = {}, double display_scale = 1) {
  return ParamDef{std::move(name), ParamType::Real, std::move(unit), def, lo, hi,
                  std::move(description), {}, std::move(display_unit), display_scale};
}
inline ParamDef angle(std::string name, double def_deg, double lo_deg, double hi_deg,
               std::string description) {
  return real(std::move(name), "rad", def_deg * kDeg, lo_deg * kDeg, hi_deg * kDeg,
              std::move(description), "deg", 1.0 / kDeg);
}
inline ParamDef integer(std::string name, std::string unit, double def, double lo, double hi,
                 std::string description) {
  return ParamDef{std::move(name), ParamType::Int, std::move(unit), def, lo, hi,
                  std::move(description)};
}
inline ParamDef boolean(std::string name, bool def, std::string description) {
  return ParamDef{std::move(name), ParamType::Bool, "", def ? 1.0 : 0.0, 0, 1, std::move(description)};
}
inline ParamDef choice(std::string name, std::vector<std::string> choices, int def,
                       std::string description) {
  return ParamDef{std::move(name), ParamType::Choice, "", double(def), 0,
                  double(choices.size() - 1), std::move(description), std::move(choices)};
}

// A free text (a file path); empty by default.
inline ParamDef text(std::string name, std::string description) {
  return ParamDef{std::move(name), ParamType::Text, "", 0, 0, 0, std::move(description)};
}

std::vector<ParamDef> robotParams();     // engine/config/model_params.cpp
std::vector<ParamDef> cameraParams();    // engine/config/model_params.cpp
std::vector<ParamDef> controlParams();   // engine/control/control_params.cpp
std::vector<ParamDef> simParams();       // engine/sim/sim_params.cpp
std::vector<ParamDef> renderParams();    // engine/sim/render_params.cpp
std::vector<ParamDef> linkParams();      // engine/config/link_params.cpp
std::vector<ParamDef> visionParams();    // engine/vision/vision_params.cpp
std::vector<ParamDef> behaviorParams();  // engine/behavior/behavior_params.cpp

}  // namespace visgrasp
