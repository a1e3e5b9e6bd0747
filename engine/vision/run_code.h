#pragma once
// Run-length codes of the band pattern (thesis 3.3.1, 3.3.2): vertical far code with its ratio
// test, horizontal near codes and the stripe count that identifies a target up close.
#include <array>
#include <vector>

#include "vision/target_spec.h"

namespace visgrasp::vision {

// A run of equal binarised pixels along a row or column.
struct Run {
  int start = 0;
  int length = 0;
  bool white = false;
  int end() const { return start + length; }
};

// Tolerances of the code checks (relative errors).
struct CodeTolerance {
  double ratio = 0.2;  // |measured / expected - 1| allowed on (V1+V2)/(V3+V4)
  double v15 = 0.4;    // |V1 / V5 - 1| allowed
};

// Far code check on the five runs V1..V5 read top to bottom. `from_top`: the thesis ratio
// (V1+V2)/(V3+V4) read scanning down from a top-left corner; otherwise (V5+V4)/(V3+V2), read
// scanning up from a bottom-right corner. Returns the family index of the best match within
// tolerance (-1 if none) and its relative ratio error in *error. One ratio alone may fit two IDs
// (the top ratio tells V2 apart, the bottom one V4): `only` >= 0 tests that index alone.
int matchFarCode(const std::array<double, 5>& runs, bool from_top, const TargetFamily& family,
                 const CodeTolerance& tol, double* error = nullptr, int only = -1);

// Thesis ratio of a spec: (V1+V2)/(V3+V4) (from_top) or (V5+V4)/(V3+V2).
double farRatio(const std::array<double, 5>& bands, bool from_top);

// Run-length encodes row or column samples (0 = black, nonzero = white) of length n, stride step.
void runLengths(const unsigned char* data, int n, int stride, int origin, std::vector<Run>& out);

// Near check (3.3.2): two horizontal codes (the white stripe runs between the bar's left and
// right silhouettes) are equal when they have the same number of stripes and every stripe edge
// agrees within tol_px.
bool nearCodesEqual(const std::vector<Run>& a, const std::vector<Run>& b, double tol_px);

// The white runs of a row code strictly inside (left, right), dropping runs that touch either end.
std::vector<Run> stripeRuns(const std::vector<Run>& row, int left, int right);

// Drops hairlines from a near row's stripe runs: white runs of 1-2 px under a quarter of the
// median stripe's width (a printed sheet's dashed glue-flap line crosses the bar's black as a
// thin dash that one row sees and the next misses; a stripe, even foreshortened, is wider).
void dropHairlines(std::vector<Run>& stripes);

// Stripe count around the circumference from the stripe centres seen on the bar: pixel columns
// converted to angles on the cylinder through the silhouette geometry (uL, uR silhouettes; lx, cx
// of the camera), then 2 pi / median angular spacing. Returns 0 when fewer than 2 stripes.
// `spread` (if given) receives (largest - smallest spacing) / median spacing: the stripes are
// equally spaced around the can, so wrong silhouettes show as unequal spacings (0 with one
// spacing).
double estimateStripeCount(const std::vector<double>& centres_px, double uL, double uR, double lx,
                           double cx, double* spread = nullptr);

}  // namespace visgrasp::vision
