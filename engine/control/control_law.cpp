#include "control/control_law.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

// Marks the status names and texts for lupdate (no Qt here; the window translates them).
#define QT_TRANSLATE_NOOP(context, text) text

namespace visgrasp {

const char* lawName(Law law) {
  switch (law) {
    case Law::Thesis:
      return "thesis";
    case Law::Dls:
      return "dls";
    case Law::Augmented:
      return "augmented";
  }
  return "?";
}

const char* statusName(ControlStatus s) {
  switch (s) {
    case ControlStatus::InvalidInput:
      return QT_TRANSLATE_NOOP("visgrasp::status", "invalid_input");
    case ControlStatus::StoppedAtSingularity:
      return QT_TRANSLATE_NOOP("visgrasp::status", "stopped_singular");
    case ControlStatus::SlowingNearSingularity:
      return QT_TRANSLATE_NOOP("visgrasp::status", "slowing_singular");
    case ControlStatus::JointAtBound:
      return QT_TRANSLATE_NOOP("visgrasp::status", "joint_at_bound");
    case ControlStatus::Saturated:
      return QT_TRANSLATE_NOOP("visgrasp::status", "saturated");
    case ControlStatus::Ok:
      return QT_TRANSLATE_NOOP("visgrasp::status", "ok");
  }
  return "?";
}

const char* statusText(ControlStatus s) {
  switch (s) {
    case ControlStatus::InvalidInput:
      return QT_TRANSLATE_NOOP("visgrasp::status",
                               "Invalid input (NaN, infinity or bad depth): stopped");
    case ControlStatus::StoppedAtSingularity:
      return QT_TRANSLATE_NOOP("visgrasp::status",
                               "Stopped at a singularity of the feature Jacobian");
    case ControlStatus::SlowingNearSingularity:
      return QT_TRANSLATE_NOOP("visgrasp::status",
                               "Slowing near a singularity of the feature Jacobian");
    case ControlStatus::JointAtBound:
      return QT_TRANSLATE_NOOP("visgrasp::status",
                               "An arm joint is at its bound: not commanded further");
    case ControlStatus::Saturated:
      return QT_TRANSLATE_NOOP("visgrasp::status",
                               "Speed limit reached: command scaled, direction kept");
    case ControlStatus::Ok:
      return QT_TRANSLATE_NOOP("visgrasp::status", "OK");
  }
  return "?";
}

double GainConfig::factor(double x) const {
  if (!adaptive || adaptive_ratio <= 1.0) return 1.0;
  const double r1 = adaptive_ratio - 1.0;
  return r1 * std::exp(-adaptive_slope * x / r1) + 1.0;
}

LawConfig LawConfig::fromParams(const ParamSet& p, const std::string& prefix) {
  LawConfig c;
  const std::string& law = p.getChoice(prefix + ".law");
  c.law = law == "thesis" ? Law::Thesis : law == "dls" ? Law::Dls : Law::Augmented;
  c.model = p.getChoice("control.model") == "thesis" ? JacobianModel::Thesis : JacobianModel::Exact;
  c.gains.k = {p.get(prefix + ".k_v"), p.get(prefix + ".k_w"), p.get(prefix + ".k_theta1"),
               p.get(prefix + ".k_theta2")};
  c.gains.adaptive = p.getBool(prefix + ".adaptive");
  c.gains.adaptive_ratio = p.get(prefix + ".adaptive_ratio");
  c.gains.adaptive_slope = p.get(prefix + ".adaptive_slope");
  c.gains.smooth_start = p.get(prefix + ".smooth_start");
  c.damping_max = p.get(prefix + ".damping_max");
  c.damping_sigma = p.get(prefix + ".damping_sigma");
  c.tilt_weight = p.get(prefix + ".tilt_weight");
  c.cond_slow = p.get("control.cond_slow");
  c.cond_stop = p.get("control.cond_stop");
  return c;
}

IbvsController::IbvsController(const RobotModel& robot, const CameraModel& camera,
                               const LawConfig& config)
    : robot_(robot), camera_(camera), config_(config) {}

void IbvsController::setConfig(const LawConfig& config) {
  config_ = config;
}

void IbvsController::setModels(const RobotModel& robot, const CameraModel& camera) {
  robot_ = robot;
  camera_ = camera;
}

namespace {

bool finite(const Eigen::MatrixXd& m) {
  return m.allFinite();
}

template <typename M>
double conditionOf(const Eigen::JacobiSVD<M>& svd) {
  const auto& s = svd.singularValues();
  const double smax = s(0), smin = s(s.size() - 1);
  if (!(smax > 0.0)) return std::numeric_limits<double>::infinity();
  return smin > smax * 1e-15 ? smax / smin : std::numeric_limits<double>::infinity();
}

// Damped least squares with damping from the smallest singular value (Nakamura / Maciejewski):
// l^2 = (1 - (s_min/eps)^2) l_max^2 when s_min < eps, else 0. eps and l_max are relative to
// s_max. Returns x = V diag(s / (s^2 + l^2)) U^T b.
template <typename M, typename V>
Eigen::Vector4d dampedSolve(const Eigen::JacobiSVD<M>& svd, const V& b, double rel_sigma,
                            double rel_damping, double& damping_out) {
  const auto& s = svd.singularValues();
  const double smax = s(0), smin = s(s.size() - 1);
  const double eps = rel_sigma * smax, lmax = rel_damping * smax;
  double l2 = 0.0;
  if (smin < eps && eps > 0.0) l2 = (1.0 - (smin / eps) * (smin / eps)) * lmax * lmax;
  damping_out = std::sqrt(l2);
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  const auto Utb = (svd.matrixU().transpose() * b).eval();
  for (int i = 0; i < s.size(); ++i) {
    const double d = s(i) * s(i) + l2;
    if (d > 0.0) x += svd.matrixV().col(i) * (s(i) / d * Utb(i));
  }
  return x;
}

}  // namespace

bool clipJointBounds(Command& u, const ArmState& arm, const RobotModel& m, double dt) {
  bool clipped = false;
  auto clip = [&](double& rate, double angle, double lo, double hi) {
    const double up = std::max(0.0, (hi - angle) / dt);
    const double down = std::min(0.0, (lo - angle) / dt);
    const double r = std::clamp(rate, down, up);
    if (r != rate) {
      rate = r;
      clipped = true;
    }
  };
  clip(u[2], arm.theta1, m.theta1_min, m.theta1_max);
  clip(u[3], arm.theta2, m.theta2_min, m.theta2_max);
  return clipped;
}

ControlOutput IbvsController::step(const ControlInput& in) {
  ControlOutput out;
  auto flag = [&](ControlStatus s) {
    out.flags |= 1u << unsigned(s);
    out.status = std::min(out.status, s);  // enum order is severity
  };
  auto stop = [&](ControlStatus s) {
    out.u.setZero();
    flag(s);
    return out;
  };

  if (!in.features.allFinite() || !in.desired.allFinite() || !in.depths.allFinite() ||
      !(in.depths.minCoeff() > 0.0) || !std::isfinite(in.arm.theta1) ||
      !std::isfinite(in.arm.theta2) || !std::isfinite(in.tilt_desired) || !std::isfinite(in.time) ||
      !(in.dt > 0.0) || !in.feedforward.allFinite())
    return stop(ControlStatus::InvalidInput);

  const Eigen::Vector4d f = centerFeatures(in.features, camera_);
  out.error = in.desired - in.features;
  out.error_norm1 = out.error.lpNorm<1>();
  const auto fj = featureJacobian(robot_, camera_, in.arm, f, in.depths, config_.model);
  out.J = fj.J;
  if (!finite(out.J)) return stop(ControlStatus::InvalidInput);

  out.gain_factor = config_.gains.factor(out.error.lpNorm<Eigen::Infinity>());
  Command v = Command::Zero();    // J^-1 e (or its bounded variant), before gains
  Command vff = Command::Zero();  // J^-1 feedforward
  const bool ff = in.feedforward.allFinite() && !in.feedforward.isZero();
  switch (config_.law) {
    case Law::Thesis: {
      Eigen::JacobiSVD<Eigen::Matrix4d> svd(out.J, Eigen::ComputeFullU | Eigen::ComputeFullV);
      out.cond = conditionOf(svd);
      if (!(out.cond <= config_.cond_stop)) return stop(ControlStatus::StoppedAtSingularity);
      if (out.cond > config_.cond_slow) {
        out.slow_factor = (config_.cond_stop - out.cond) / (config_.cond_stop - config_.cond_slow);
        flag(ControlStatus::SlowingNearSingularity);
      }
      v = svd.solve(out.error) * out.slow_factor;
      if (ff) vff = svd.solve(in.feedforward) * out.slow_factor;
      break;
    }
    case Law::Dls: {
      Eigen::JacobiSVD<Eigen::Matrix4d> svd(out.J, Eigen::ComputeFullU | Eigen::ComputeFullV);
      out.cond = conditionOf(svd);
      v = dampedSolve(svd, out.error, config_.damping_sigma, config_.damping_max, out.damping);
      if (ff)
        vff = dampedSolve(svd, in.feedforward, config_.damping_sigma, config_.damping_max,
                          out.damping);
      if (out.damping > 0.0) flag(ControlStatus::SlowingNearSingularity);
      break;
    }
    case Law::Augmented: {
      // Fifth row: lx * w * d(tilt)/dt = lx * w * (dtheta1 + dtheta2),
      // error lx * w * (tilt_d - tilt).
      Eigen::Matrix<double, 5, 4> Ja;
      Eigen::Matrix<double, 5, 1> ea;
      const double w = camera_.lx * config_.tilt_weight;
      Ja.topRows<4>() = out.J;
      Ja.row(4) << 0.0, 0.0, w, w;
      ea.head<4>() = out.error;
      ea(4) = w * (in.tilt_desired - in.arm.tilt());
      // Full U (5x5): Eigen offers thin U/V only for dynamic sizes (Debug builds assert).
      Eigen::JacobiSVD<Eigen::Matrix<double, 5, 4>> svd(Ja,
                                                        Eigen::ComputeFullU | Eigen::ComputeFullV);
      out.cond = conditionOf(svd);
      v = dampedSolve(svd, ea, config_.damping_sigma, config_.damping_max, out.damping);
      if (ff) {
        Eigen::Matrix<double, 5, 1> fa;
        fa << in.feedforward, 0.0;
        vff = dampedSolve(svd, fa, config_.damping_sigma, config_.damping_max, out.damping);
      }
      if (out.damping > 0.0) flag(ControlStatus::SlowingNearSingularity);
      break;
    }
  }
  Command u = config_.gains.k.cwiseProduct(v) * out.gain_factor - vff;

  if (config_.gains.smooth_start > 0.0) {
    if (!started_) {
      started_ = true;
      t0_ = in.time;
      u0_ = u;
    }
    u -= u0_ * std::exp(-config_.gains.smooth_start * (in.time - t0_));
  }

  out.saturation = saturateCommand(u, speedLimits(robot_));
  if (out.saturation < 1.0) flag(ControlStatus::Saturated);
  if (clipJointBounds(u, in.arm, robot_, in.dt)) flag(ControlStatus::JointAtBound);
  if (!u.allFinite()) return stop(ControlStatus::InvalidInput);
  out.u = u;
  return out;
}

}  // namespace visgrasp
