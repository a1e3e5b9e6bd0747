#include "cli_common.h"

#include <QTextStream>
#include <cmath>

#include "command.h"
#include "visgrasp_paths.h"

namespace visgrasp::cli {

std::optional<std::vector<double>> parseList(const QString& text, int n) {
  const QStringList parts = text.split(',');
  if (parts.size() != n) return std::nullopt;
  std::vector<double> out;
  for (const QString& p : parts) {
    bool ok = false;
    const double v = p.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v)) return std::nullopt;
    out.push_back(v);
  }
  return out;
}

void addModelOptions(QCommandLineParser& parser) {
  parser.addOption({"robot", "Robot profile (YAML).", "FILE"});
  parser.addOption({"camera", "Camera file (YAML, or an OpenCV calibration file).", "FILE"});
  parser.addOption({"param", "Override a declared parameter, e.g. robot.L1=0.3 (repeatable).",
                    "KEY=VALUE"});
}

ParamSet loadModelOptions(const QCommandLineParser& parser) {
  ParamSet p;
  if (parser.isSet("robot")) p.loadFile(parser.value("robot").toStdString(), {"robot."});
  if (parser.isSet("camera")) p.loadFile(parser.value("camera").toStdString(), {"camera."});
  for (const QString& a : parser.values("param")) p.applyOverride(a.toStdString());
  return p;
}

bool parseArgs(QCommandLineParser& parser, const QString& command, const QStringList& args,
               int& exit_code) {
  const QCommandLineOption help({"h", "help"}, "Show this help.");
  parser.addOption(help);
  if (!parser.parse(QStringList{"visgrasp-cli " + command} + args)) {
    exit_code = usageError(command, parser.errorText());
    return false;
  }
  if (parser.isSet(help)) {
    QTextStream(stdout) << parser.helpText();
    exit_code = 0;
    return false;
  }
  return true;
}

TargetFamily loadTargetOption(const QCommandLineParser& parser) {
  return loadTargetFamily(parser.isSet("target")
                              ? parser.value("target").toStdString()
                              : std::string(VISGRASP_RESOURCE_DIR) + "/targets/family.yaml");
}

QJsonArray toJson(const Eigen::MatrixXd& m) {
  auto row = [&](Eigen::Index r) {
    QJsonArray a;
    for (Eigen::Index c = 0; c < m.cols(); ++c) a.append(m(r, c));
    return a;
  };
  if (m.cols() == 1) {
    QJsonArray a;
    for (Eigen::Index r = 0; r < m.rows(); ++r) a.append(m(r, 0));
    return a;
  }
  QJsonArray rows;
  for (Eigen::Index r = 0; r < m.rows(); ++r) rows.append(row(r));
  return rows;
}

}  // namespace visgrasp::cli
