#pragma once
// The IBVS control laws (thesis (2.32) and its bounded variants), configured once per behaviour
// and stepped each tick, open for inspection (condition number, damping, status).
#include <Eigen/Core>
#include <string>

#include "config/models.h"
#include "control/kinematics.h"

namespace visgrasp {

enum class Law {
  Thesis,     // u = K J^-1 (f_d - f), (2.32), with a slow-down band and a stop on the condition
  Dls,        // u = K J^T (J J^T + l^2 I)^-1 (f_d - f), damping l from the smallest singular value
  Augmented,  // the camera-tilt row (docs/control.md) appended, solved by damped least squares
};
const char* lawName(Law law);  // "thesis", "dls", "augmented"

// Status of one control step, most severe first. Several may hold; `status` is the most severe,
// `flags` has a bit (1 << int(status)) for each one that held.
enum class ControlStatus {
  InvalidInput,            // NaN, infinity or a non-positive depth in the input: zero command
  StoppedAtSingularity,    // condition number above cond_stop: zero command
  SlowingNearSingularity,  // thesis law in the slow-down band, or damping active
  JointAtBound,            // a joint at a bound: its rate was clipped so it goes no further
  Saturated,               // a speed limit was hit: all axes scaled by the worst ratio
  Ok,
};
const char* statusName(ControlStatus s);  // short machine name, e.g. "joint_at_bound"
const char* statusText(ControlStatus s);  // one line for people

// Gains of one behaviour: K = diag(k) * a(||e||_inf), with the adaptive factor
// a(x) = (r - 1) exp(-s x / (r - 1)) + 1 (a(0) = r, a(inf) = 1, a'(0) = -s; ViSP's
// vpAdaptiveGain with lambda_inf = 1), and an optional smooth start
// u(t) = u_raw(t) - u_raw(t0) exp(-mu (t - t0)) (ViSP's computeControlLaw(t)).
struct GainConfig {
  Eigen::Vector4d k{0.5, 0.5, 0.5, 0.5};  // 1/s, on v_B, w_B, dtheta1, dtheta2
  bool adaptive = false;
  double adaptive_ratio = 3.0;   // a(0)
  double adaptive_slope = 0.02;  // s, 1/px
  double smooth_start = 0.0;     // mu, 1/s; 0 = off

  double factor(double error_inf) const;
};

struct LawConfig {
  Law law = Law::Augmented;
  JacobianModel model = JacobianModel::Exact;
  GainConfig gains;
  double damping_max = 0.001;    // largest damping, relative to the largest singular value
  double damping_sigma = 0.001;  // damping starts when sigma_min / sigma_max falls below this
  double tilt_weight = 1.0;      // weight of the tilt row (augmented law)
  double cond_slow = 1e6;        // thesis law: slow down above this condition number
  double cond_stop = 1e9;        // thesis law: stop above this condition number

  // Reads "<prefix>.law", "<prefix>.k_v", ... (prefix "far" or "near") and "control.model".
  static LawConfig fromParams(const ParamSet& p, const std::string& prefix);
};

struct ControlInput {
  Eigen::Vector4d features;  // [u1 v1 u2 v2] top-left, bottom-right; pixels from the top-left pixel
  Eigen::Vector4d desired;   // the same for the goal
  Eigen::Vector2d depths;    // z1, z2 (m)
  ArmState arm;              // measured joint angles
  double tilt_desired = 0.0;  // camera tilt recorded with the desired features (rad)
  // Image motion not caused by the robot (a moving target), px/s: compensated as
  // u = K J^+ e - J^+ feedforward (ViSP's eye-in-hand tracking term).
  Eigen::Vector4d feedforward = Eigen::Vector4d::Zero();
  double time = 0.0;       // s, for the smooth start
  double dt = 1.0 / 30.0;  // s, the control period (for joint bounds)
};

struct ControlOutput {
  Command u = Command::Zero();
  ControlStatus status = ControlStatus::Ok;
  unsigned flags = 0;
  double cond = 0.0;         // condition number of the matrix the law inverts
  double damping = 0.0;      // absolute damping used (px per unit command); 0 when none
  double gain_factor = 1.0;  // adaptive factor applied
  double slow_factor = 1.0;  // thesis law's slow-down factor
  double saturation = 1.0;   // scale applied to keep speed limits (1 = none)
  Eigen::Vector4d error = Eigen::Vector4d::Zero();  // f_d - f, px
  double error_norm1 = 0.0;                         // ||f_d - f||_1, px
  Eigen::Matrix4d J = Eigen::Matrix4d::Zero();

  bool has(ControlStatus s) const { return flags & (1u << unsigned(s)); }
};

// One behaviour's controller. Owned and stepped by one thread.
class IbvsController {
 public:
  IbvsController(const RobotModel& robot, const CameraModel& camera, const LawConfig& config);

  void setConfig(const LawConfig& config);
  void setModels(const RobotModel& robot, const CameraModel& camera);
  const LawConfig& config() const { return config_; }
  // Restarts the smooth start (call when the behaviour becomes active).
  void reset() { started_ = false; }

  ControlOutput step(const ControlInput& in);

 private:
  RobotModel robot_;
  CameraModel camera_;
  LawConfig config_;
  bool started_ = false;
  double t0_ = 0.0;
  Command u0_ = Command::Zero();
};

// Clips joint rates so that neither joint moves further past its bound within dt.
// Returns true when a rate was clipped.
bool clipJointBounds(Command& u, const ArmState& arm, const RobotModel& m, double dt);

}  // namespace visgrasp
