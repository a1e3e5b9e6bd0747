#pragma once
// The printed target: a barcode-like band pattern wrapped around an upright cylinder (thesis 3.2).
//
// Geometry conventions (shared with the simulator's renderer and ground truth). The pattern is
// five horizontal bands, top to bottom: black V1, white V2, black V3, white V4, black V5, with
// V1 == V5; V2, V3, V4 encode the far-range ID (ratio-based, see docs/target.md). Around V3 run
// `stripe_count` white vertical stripes, equally spaced over the full circumference (so the code
// reads the same from any side), each `stripe_white_fraction` of a period wide; they leave a black
// margin `stripe_margin` at the top and the bottom of V3 so the bar's corners stay black. A white
// quiet zone `quiet` is printed above V1 and below V5; the rest of the can has albedo
// `can_albedo`. Target frame {T}: origin = the target's reference point, ON THE CYLINDER AXIS at
// the VERTICAL CENTRE OF THE PATTERN (between the top of V1 and the bottom of V5); y DOWN along the
// axis (like every visgrasp frame), x and z horizontal. A surface point at height h (metres DOWN
// from the top of V1, so h in [0, patternHeight()] on the pattern) and angle phi (radians) is
//   p_T = (R sin(phi), h - patternHeight()/2, -R cos(phi)),   R = diameter / 2:
// phi = 0 faces -z_T (towards a camera looking along +z at a target whose frame is parallel to the
// world's) and phi = +pi/2 faces +x_T. phi = 0 is also the seam of the printed sheet (its left cut
// edge); the sheet's x coordinate is R * phi, so the print reads left to right seen from outside.
// Stripe k (k = 0..stripe_count-1) is centred at phi = (k + 0.5) * 2 pi / stripe_count, so the
// seam falls in the middle of a black gap. Everything is in metres in code, millimetres in files.
#include <array>
#include <string>
#include <vector>

namespace visgrasp {

// One target: cylinder, band heights and near-range stripe code (metres, radians).
struct TargetSpec {
  int id = 0;
  std::string name = "default";
  double diameter = 0.070;     // cylinder (can) diameter, m
  double can_height = 0.120;   // can height, m (for rendering the whole can)
  double pattern_top = 0.010;  // from the can's top rim down to the top of V1, m
  double quiet = 0.008;        // white margin printed above V1 and below V5, m
  std::array<double, 5> bands = {0.014, 0.014, 0.044, 0.014, 0.014};  // V1..V5, m, top to bottom
  int stripe_count = 12;                // white stripes around the circumference in V3
  double stripe_white_fraction = 0.35;  // stripe width / stripe period (angular)
  double stripe_margin = 0.006;         // black margin above and below the stripes inside V3, m
  double can_albedo = 0.55;             // reflectance of the can outside the printed sheet, 0..1

  double radius() const { return 0.5 * diameter; }
  double circumference() const;
  double patternHeight() const;    // V1 + ... + V5, m
  double bandTop(int band) const;  // h of the top of band (0 = V1 .. 4 = V5), m
  double bandBottom(int band) const { return bandTop(band) + bands[band]; }
  // h of the pattern's vertical centre (the reference point) measured down from the can's top.
  double referenceBelowCanTop() const { return pattern_top + 0.5 * patternHeight(); }
  // Far ID code: x = (V1+V2)/(V1+V2+V3+V4) and z = (V4+V5)/(V2+V3+V4+V5) (thesis's ratio test;
  // both invariant to a threshold bias that widens every black band alike).
  double codeTop() const;
  double codeBottom() const;
  double aspect() const { return diameter / patternHeight(); }  // width / height of far box
  double nearAspect() const { return diameter / bands[2]; }     // width / height of V3 box
  bool operator==(const TargetSpec&) const = default;
};

// Several targets that can be told apart (distinct far codes and distinct stripe counts).
struct TargetFamily {
  std::vector<TargetSpec> targets;
  const TargetSpec* find(int id) const;  // nullptr when absent
};

// The built-in default target (ID 0; identical to resources/targets/default.yaml).
TargetSpec defaultTargetSpec();
// The built-in family (IDs 0..3; identical to resources/targets/family.yaml).
TargetFamily defaultTargetFamily();

// Reads a target file (YAML, mm): a `target:` map, or the first entry of a `targets:` list.
// Throws visgrasp::ConfigError naming the file, the key and the reason.
TargetSpec loadTargetSpec(const std::string& path);
// Reads every target of a file (`targets:` list or single `target:`), checks IDs are distinct
// and codes distinguishable. Throws visgrasp::ConfigError.
TargetFamily loadTargetFamily(const std::string& path);
// Checks one spec (bands >= minimum, V1 == V5, margins fit...); throws ConfigError(where: why).
void validateTargetSpec(const TargetSpec& spec, const std::string& where);
// Writes a spec (mm) as YAML, the format loadTargetSpec reads.
void saveTargetSpec(const TargetSpec& spec, const std::string& path);

// Which band (0..4 = V1..V5) height h (m, down from the top of V1) lies in; -1 above the
// pattern, 5 below it.
int bandAt(const TargetSpec& spec, double h);
// Reflectance of the printed sheet / can surface at height h (m, down from the top of V1; the can
// spans h in [-pattern_top, can_height - pattern_top]) and angle phi (rad, any value, wraps):
// 0 black, 1 white (pattern and quiet zone), can_albedo elsewhere on the can.
double targetAlbedo(const TargetSpec& spec, double h, double phi);
// The heights (m, as targetAlbedo's h) where the print's albedo can change along the can: can
// top and bottom, quiet zone, band edges, stripe margins; sorted (a height may repeat).
std::array<double, 12> albedoBreakpoints(const TargetSpec& spec);
// Fraction of white over a small rectangle [h0,h1] x [phi0,phi1] (exact box average of the
// pattern, for anti-aliased rendering). `cuts`: albedoBreakpoints(spec), if the caller keeps them.
double targetAlbedoBox(const TargetSpec& spec, double h0, double h1, double phi0, double phi1,
                       const std::array<double, 12>* cuts = nullptr);
// True when angle phi (rad) is inside a white stripe of V3 (ignores the height).
bool inStripe(const TargetSpec& spec, double phi);

}  // namespace visgrasp
