#include "vision/run_code.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace visgrasp::vision {

double farRatio(const std::array<double, 5>& b, bool from_top) {
  return from_top ? (b[0] + b[1]) / (b[2] + b[3]) : (b[4] + b[3]) / (b[2] + b[1]);
}

int matchFarCode(const std::array<double, 5>& runs, bool from_top, const TargetFamily& family,
                 const CodeTolerance& tol, double* error, int only) {
  for (double r : runs)
    if (!(r > 0)) return -1;
  if (std::abs(runs[0] / runs[4] - 1.0) > tol.v15) return -1;
  const double measured = farRatio(runs, from_top);
  // Beyond the thesis's ratio: every adjacent black+white pair, relative to V1+..+V4 (all
  // invariant to a threshold bias), must fit too, so textures rarely pass.
  auto pairs = [](const std::array<double, 5>& b, int j) {
    return (b[j] + b[j + 1]) / (b[0] + b[1] + b[2] + b[3]);
  };
  int best = -1;
  double best_err = tol.ratio;
  for (size_t i = 0; i < family.targets.size(); ++i) {
    if (only >= 0 && static_cast<int>(i) != only) continue;
    const double expected = farRatio(family.targets[i].bands, from_top);
    const double err = std::abs(measured / expected - 1.0);
    bool pairs_ok = true;
    for (int j = 0; j < 4; ++j)
      pairs_ok &= std::abs(pairs(runs, j) / pairs(family.targets[i].bands, j) - 1.0) <= tol.ratio;
    if (pairs_ok && err <= best_err) {
      best_err = err;
      best = static_cast<int>(i);
    }
  }
  if (error) *error = best >= 0 ? best_err : 1e9;
  return best;
}

void runLengths(const unsigned char* data, int n, int stride, int origin, std::vector<Run>& out) {
  out.clear();
  if (n <= 0) return;
  bool colour = data[0] != 0;
  int start = 0;
  for (int i = 1; i < n; ++i) {
    const bool c = data[static_cast<long>(i) * stride] != 0;
    if (c != colour) {
      out.push_back(Run{origin + start, i - start, colour});
      colour = c;
      start = i;
    }
  }
  out.push_back(Run{origin + start, n - start, colour});
}

std::vector<Run> stripeRuns(const std::vector<Run>& row, int left, int right) {
  std::vector<Run> s;
  for (const Run& r : row)
    if (r.white && r.start > left && r.end() < right) s.push_back(r);
  return s;
}

void dropHairlines(std::vector<Run>& stripes) {
  if (stripes.size() < 2) return;
  std::vector<int> len;
  for (const Run& r : stripes) len.push_back(r.length);
  std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
  const int median = len[len.size() / 2];
  std::erase_if(stripes, [&](const Run& r) { return r.length <= 2 && 4 * r.length < median; });
}

bool nearCodesEqual(const std::vector<Run>& a, const std::vector<Run>& b, double tol_px) {
  if (a.size() != b.size() || a.empty()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::abs(a[i].start - b[i].start) > tol_px) return false;
    if (std::abs(a[i].end() - b[i].end()) > tol_px) return false;
  }
  return true;
}

double estimateStripeCount(const std::vector<double>& centres_px, double uL, double uR, double lx,
                           double cx, double* spread) {
  if (spread) *spread = HUGE_VAL;
  if (centres_px.size() < 2 || !(uR > uL) || !(lx > 0)) return 0;
  // Horizontal viewing angles; the axis direction bisects the two silhouette directions, and the
  // half angle between them gives R/d = sin(half) (exact for a level camera).
  const double thL = std::atan((uL - cx) / lx), thR = std::atan((uR - cx) / lx);
  const double axis = 0.5 * (thL + thR), half = 0.5 * (thR - thL);
  const double rho = std::sin(half);  // R / d
  std::vector<double> alpha;
  for (double u : centres_px) {
    const double t = std::tan(std::atan((u - cx) / lx) - axis);
    // t (d - R cos a) = R sin a  ->  a = asin(t / (rho sqrt(1 + t^2))) - atan(t)
    const double s = std::clamp(t / (rho * std::sqrt(1 + t * t)), -1.0, 1.0);
    alpha.push_back(std::asin(s) - std::atan(t));
  }
  std::sort(alpha.begin(), alpha.end());
  std::vector<double> gaps;
  for (size_t i = 1; i < alpha.size(); ++i) gaps.push_back(alpha[i] - alpha[i - 1]);
  const auto [lo, hi] = std::minmax_element(gaps.begin(), gaps.end());
  const double range = *hi - *lo;
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  const double g = gaps[gaps.size() / 2];
  if (g <= 1e-6) return 0;
  if (spread) *spread = range / g;
  return 2 * std::numbers::pi / g;
}

}  // namespace visgrasp::vision
