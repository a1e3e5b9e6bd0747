// visgrasp-cli jacobian: the feature Jacobian (and optionally one control step) at one state.
#include <Eigen/SVD>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <limits>

#include "cli_common.h"
#include "command.h"
#include "control/control_law.h"

namespace visgrasp::cli {
namespace {

int runJacobian(const QStringList& args) {
  const QString name = "jacobian";
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Prints the feature Jacobian J (4x4), J_image (4x6), J_robot (6x4) and its condition "
      "number as JSON; with --desired also one control step u and its status.");
  parser.addOption({"theta1", "Shoulder angle (rad).", "RAD"});
  parser.addOption({"theta2", "Elbow angle (rad).", "RAD"});
  parser.addOption({"features", "Top-left and bottom-right corners, image pixels.", "u1,v1,u2,v2"});
  parser.addOption({"depths", "Depths of the two points (m).", "z1,z2"});
  parser.addOption({"model", "Twist transform: exact (default) or thesis (2.27).", "exact|thesis"});
  parser.addOption({"desired", "Desired features, image pixels.", "u1,v1,u2,v2"});
  parser.addOption({"law", "Control law (default: the far behaviour's law).",
                    "thesis|dls|augmented"});
  parser.addOption({"gains", "Diagonal of K (1/s).", "k1,k2,k3,k4"});
  parser.addOption({"tilt-desired", "Camera tilt at the desired features (rad; default: current).",
                    "RAD"});
  addModelOptions(parser);
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  if (!parser.positionalArguments().isEmpty())
    return usageError(name, "unexpected argument '" + parser.positionalArguments().first() + "'");

  auto number = [&](const char* opt, double& out) {
    if (!parser.isSet(opt)) return false;
    const auto v = parseList(parser.value(opt), 1);
    if (!v) return false;
    out = (*v)[0];
    return true;
  };
  ArmState arm;
  if (!number("theta1", arm.theta1)) return usageError(name, "--theta1 RAD is required (a number)");
  if (!number("theta2", arm.theta2)) return usageError(name, "--theta2 RAD is required (a number)");
  const auto feats = parseList(parser.value("features"), 4);
  if (!feats) return usageError(name, "--features needs four numbers u1,v1,u2,v2");
  const auto depths = parseList(parser.value("depths"), 2);
  if (!depths || (*depths)[0] <= 0 || (*depths)[1] <= 0)
    return usageError(name, "--depths needs two positive numbers z1,z2 (m)");

  ParamSet params;
  try {
    params = loadModelOptions(parser);
    if (parser.isSet("model")) params.setFromText("control.model", parser.value("model").toStdString(), "--model");
    if (parser.isSet("law")) params.setFromText("far.law", parser.value("law").toStdString(), "--law");
  } catch (const ConfigError& e) {
    return usageError(name, QString::fromStdString(e.what()));
  }
  const RobotModel robot = RobotModel::fromParams(params);
  const CameraModel camera = CameraModel::fromParams(params);
  LawConfig law = LawConfig::fromParams(params, "far");
  if (parser.isSet("gains")) {
    const auto k = parseList(parser.value("gains"), 4);
    if (!k) return usageError(name, "--gains needs four numbers k1,k2,k3,k4");
    law.gains.k = Eigen::Vector4d((*k)[0], (*k)[1], (*k)[2], (*k)[3]);
  }

  const Eigen::Vector4d f((*feats)[0], (*feats)[1], (*feats)[2], (*feats)[3]);
  const Eigen::Vector2d z((*depths)[0], (*depths)[1]);
  const auto fj = featureJacobian(robot, camera, arm, centerFeatures(f, camera), z, law.model);
  Eigen::JacobiSVD<Eigen::Matrix4d> svd(fj.J);
  const auto& s = svd.singularValues();
  const double cond = s(3) > s(0) * 1e-15 ? s(0) / s(3) : std::numeric_limits<double>::infinity();

  QJsonObject out;
  out["J"] = toJson(fj.J);
  out["J_image"] = toJson(fj.J_image);
  out["J_robot"] = toJson(fj.J_robot);
  out["cond"] = std::isfinite(cond) ? QJsonValue(cond) : QJsonValue("inf");
  out["model"] = law.model == JacobianModel::Exact ? "exact" : "thesis";

  if (parser.isSet("desired")) {
    const auto d = parseList(parser.value("desired"), 4);
    if (!d) return usageError(name, "--desired needs four numbers u1,v1,u2,v2");
    ControlInput in;
    in.features = f;
    in.desired = Eigen::Vector4d((*d)[0], (*d)[1], (*d)[2], (*d)[3]);
    in.depths = z;
    in.arm = arm;
    in.tilt_desired = arm.tilt();
    if (parser.isSet("tilt-desired") && !number("tilt-desired", in.tilt_desired))
      return usageError(name, "--tilt-desired needs a number (rad)");
    IbvsController controller(robot, camera, law);
    const ControlOutput o = controller.step(in);
    out["law"] = lawName(law.law);
    out["u"] = toJson(o.u);
    out["status"] = statusName(o.status);
    out["status_text"] = statusText(o.status);
    out["law_cond"] = std::isfinite(o.cond) ? QJsonValue(o.cond) : QJsonValue("inf");
    out["damping"] = o.damping;
    out["error_norm1"] = o.error_norm1;
  }
  QTextStream(stdout) << QJsonDocument(out).toJson(QJsonDocument::Compact) << "\n";
  return 0;
}

const Registrar reg("jacobian", "Feature Jacobian and one control step at a given state",
                    runJacobian);

}  // namespace
}  // namespace visgrasp::cli
