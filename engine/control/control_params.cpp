// Parameters of the IBVS controllers: one set per behaviour ("far", "near"), declared once.
#include "config/param_tables.h"

namespace visgrasp {

namespace {
void addBehaviour(std::vector<ParamDef>& t, const std::string& p, const std::string& who,
                  double k) {
  t.push_back(choice(p + ".law", {"thesis", "dls", "augmented"}, 2,
                     who + ": control law (thesis = K J^-1 e, eq. 2.32)"));
  t.push_back(real(p + ".k_v", "1/s", k, 0, 20, who + ": gain on the base speed v_B"));
  t.push_back(real(p + ".k_w", "1/s", k, 0, 20, who + ": gain on the base yaw rate w_B"));
  t.push_back(real(p + ".k_theta1", "1/s", k, 0, 20, who + ": gain on the shoulder rate"));
  t.push_back(real(p + ".k_theta2", "1/s", k, 0, 20, who + ": gain on the elbow rate"));
  t.push_back(boolean(p + ".adaptive", false,
                      who + ": adaptive gain, higher near convergence (vpAdaptiveGain)"));
  t.push_back(real(p + ".adaptive_ratio", "", 3.0, 1.0, 50.0,
                   who + ": adaptive gain at zero error over gain far from it"));
  t.push_back(real(p + ".adaptive_slope", "1/px", 0.02, 0.0, 10.0,
                   who + ": slope of the adaptive gain at zero error"));
  t.push_back(real(p + ".smooth_start", "1/s", 0.0, 0.0, 100.0,
                   who + ": smooth start rate mu (0 = off): commands start at zero"));
  t.push_back(real(p + ".damping_max", "", 0.001, 0.0, 1.0,
                   who + ": largest damping, relative to the largest singular value"));
  t.push_back(real(p + ".damping_sigma", "", 0.001, 0.0, 1.0,
                   who + ": damping starts below this smallest-to-largest singular value ratio"));
  t.push_back(real(p + ".tilt_weight", "", 1.0, 0.0, 100.0,
                   who + ": weight of the camera-tilt row (augmented law)"));
  t.push_back(real(p + ".threshold", "px", 8.0, 0.0, 1000.0,
                   who + ": feature error 1-norm at which the goal counts as reached"));
}
}  // namespace

std::vector<ParamDef> controlParams() {
  std::vector<ParamDef> t;
  t.push_back(choice("control.model", {"exact", "thesis"}, 0,
                     "Twist transform: exact (docs/control.md) or as printed in the thesis (2.27)"));
  t.push_back(real("control.cond_slow", "", 1e6, 1.0, 1e15,
                   "Thesis law: slow down above this condition number"));
  t.push_back(real("control.cond_stop", "", 1e9, 1.0, 1e16,
                   "Thesis law: stop above this condition number"));
  addBehaviour(t, "far", "Approach far", 0.5);
  addBehaviour(t, "near", "Approach near", 0.5);
  return t;
}

}  // namespace visgrasp
