// visgrasp-cli simulate: a scenario's closed loop, faster than real time, into a run folder.
#include <QApplication>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <cmath>

#include "behavior/telemetry_csv.h"
#include "cli_common.h"
#include "command.h"
#include "plot/run_figures.h"
#include "sim/sim_run.h"

namespace visgrasp::cli {
namespace {

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

QJsonObject summaryJson(const Scenario& sc, const RunSummary& s) {
  QJsonObject o;
  o["scenario"] = QString::fromStdString(sc.name);
  o["law"] = QString::fromStdString(s.law);
  o["camera"] = QString::fromStdString(sc.params.getChoice("sim.camera"));
  o["depth"] = QString::fromStdString(sc.params.getChoice("sim.depth"));
  o["seed"] = double(sc.seed);
  o["outcome"] = QString::fromStdString(s.outcome);
  o["converged"] = s.converged;
  o["time_to_converge_s"] = number(s.time_to_converge);
  o["time_to_grasp_s"] = number(s.time_to_grasp);
  o["frames_without_detection"] = double(s.frames_without_detection);
  o["final_error_px"] = number(s.final_error_px);
  o["max_arm_overshoot_rad"] = s.max_overshoot;
  o["max_arm_overshoot_deg"] = s.max_overshoot * 180.0 / M_PI;
  o["overshoot_theta1_rad"] = s.overshoot_theta1;
  o["overshoot_theta2_rad"] = s.overshoot_theta2;
  o["final_distance_m"] = number(s.final_distance);
  o["simulated_s"] = s.duration;
  o["ticks"] = double(s.ticks);
  return o;
}

int runSimulate(const QStringList& args) {
  const QString name = "simulate";
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Runs a scenario's closed loop faster than real time (deterministic for a seed) and writes "
      "telemetry.csv, summary.json and figures into DIR.");
  parser.addPositionalArgument("scenario", "Scenario file (YAML).");
  parser.addOption({"out", "Run folder to write (created).", "DIR"});
  parser.addOption({"camera", "Simulated camera.", "ideal|rendered"});
  parser.addOption({"law", "Control law of both behaviours.", "thesis|dls|augmented"});
  parser.addOption({"seed", "Random seed (noise, dropouts).", "N"});
  parser.addOption({"param", "Override a declared parameter (repeatable).", "KEY=VALUE"});
  parser.addOption({"no-figures", "Skip the PNG figures."});
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  if (parser.positionalArguments().size() != 1)
    return usageError(name, "needs exactly one SCENARIO file");
  if (!parser.isSet("out")) return usageError(name, "--out DIR is required");

  Scenario sc;
  try {
    sc = loadScenario(parser.positionalArguments().first().toStdString());
    if (parser.isSet("camera"))
      sc.params.setFromText("sim.camera", parser.value("camera").toStdString(), "--camera");
    if (parser.isSet("law")) {
      sc.params.setFromText("far.law", parser.value("law").toStdString(), "--law");
      sc.params.setFromText("near.law", parser.value("law").toStdString(), "--law");
    }
    for (const QString& a : parser.values("param")) sc.params.applyOverride(a.toStdString());
    if (parser.isSet("seed")) {
      bool ok = false;
      sc.seed = parser.value("seed").toUInt(&ok);
      if (!ok) return usageError(name, "--seed needs a whole number");
    }
    finalizeScenario(sc);
  } catch (const ConfigError& e) {
    QTextStream(stderr) << "visgrasp-cli simulate: " << e.what() << "\n";
    return 2;
  }

  const QString dir = parser.value("out");
  if (!QDir().mkpath(dir)) {
    QTextStream(stderr) << "visgrasp-cli simulate: cannot create " << dir << "\n";
    return 1;
  }
  const RunResult run = runScenario(sc);
  try {
    TelemetryWriter telemetry((dir + "/telemetry.csv").toStdString());
    for (const auto& r : run.ticks) telemetry.write(r);
    QFile events(dir + "/events.csv");
    if (!events.open(QIODevice::WriteOnly | QIODevice::Text))
      throw ConfigError((dir + "/events.csv: cannot write").toStdString());
    QTextStream ev(&events);
    ev << "time[s],kind,text\n";
    for (const auto& e : run.events)
      ev << e.time << "," << QString::fromStdString(e.kind) << ",\""
         << QString::fromStdString(e.text).replace('"', "'") << "\"\n";
    sc.params.saveFile((dir + "/config.yaml").toStdString());
  } catch (const ConfigError& e) {
    QTextStream(stderr) << "visgrasp-cli simulate: " << e.what() << "\n";
    return 1;
  }
  if (!parser.isSet("no-figures")) {
    // Qt Charts draw through widgets: a QApplication, offscreen when there is no display.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    int argc = 1;
    char arg0[] = "visgrasp-cli";
    char* argv[] = {arg0, nullptr};
    QApplication app(argc, argv);
    plot::RunFigureInfo info;
    const CameraModel cam = CameraModel::fromParams(sc.params);
    info.image_size = QSize(cam.width, cam.height);
    info.target_xz = QPointF(sc.world.target_start.center_w.x(), sc.world.target_start.center_w.z());
    info.title = QString::fromStdString(sc.name) + " (" + QString::fromStdString(run.summary.law) + ")";
    QString error;
    if (!plot::writeRunFigures(run.ticks, info, dir, &error)) {
      QTextStream(stderr) << "visgrasp-cli simulate: figures: " << error << "\n";
      return 1;
    }
  }
  QFile summary(dir + "/summary.json");
  if (!summary.open(QIODevice::WriteOnly)) {
    QTextStream(stderr) << "visgrasp-cli simulate: cannot write " << summary.fileName() << "\n";
    return 1;
  }
  const QByteArray json = QJsonDocument(summaryJson(sc, run.summary)).toJson();
  summary.write(json);
  QTextStream(stdout) << json;
  return 0;
}

const Registrar reg("simulate", "Run a scenario in the simulator into a run folder", runSimulate);

}  // namespace
}  // namespace visgrasp::cli
