// visgrasp-cli simulate: a scenario's closed loop, faster than real time, into a run folder.
#include <QApplication>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <atomic>
#include <cmath>
#include <thread>

#include "behavior/telemetry_csv.h"
#include "cli_common.h"
#include "command.h"
#include "plot/run_figures.h"
#include "sim/batch.h"
#include "sim/sim_run.h"
#include "visgrasp_paths.h"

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


QJsonObject statsJson(const LawStats& s) {
  QJsonObject o;
  o["law"] = QString::fromStdString(s.law);
  o["runs"] = s.runs;
  o["grasped"] = s.grasped;
  o["success_rate"] = s.runs ? double(s.grasped) / s.runs : 0.0;
  o["static_success_rate"] = s.static_runs ? double(s.static_grasped) / s.static_runs : QJsonValue();
  o["moving_success_rate"] = s.moving_runs ? double(s.moving_grasped) / s.moving_runs : QJsonValue();
  o["static_runs"] = s.static_runs;
  o["moving_runs"] = s.moving_runs;
  o["median_time_to_grasp_s"] = number(s.median_time_to_grasp);
  o["p95_time_to_grasp_s"] = number(s.p95_time_to_grasp);
  o["median_arm_overshoot_deg"] = number(s.median_overshoot * 180 / M_PI);
  o["max_arm_overshoot_deg"] = number(s.max_overshoot * 180 / M_PI);
  QJsonObject f;
  for (const auto& [cause, n] : s.failures) f[QString::fromStdString(cause)] = n;
  o["failures"] = f;
  return o;
}

// Runs every scenario with every law on all cores; prints one table row (or JSON) per law.
int runBatch(const Scenario& base, const BatchOptions& opt, QStringList laws, bool json) {
  if (laws.isEmpty()) laws << QString::fromStdString(base.params.getChoice("far.law"));
  const std::vector<Scenario> cases = makeBatch(base, opt);
  QTextStream out(stdout);
  QJsonArray all;
  if (!json)
    out << QString("%1 %2 %3 %4 %5 %6 %7 %8  %9\n")
               .arg("law", -10).arg("runs", 5).arg("grasp%", 7).arg("static%", 8).arg("moving%", 8)
               .arg("t_med[s]", 9).arg("t_p95[s]", 9).arg("overshoot_max[deg]", 19).arg("failures");
  for (const QString& law : laws) {
    std::vector<BatchRun> runs(cases.size());
    std::atomic<size_t> next{0};
    auto worker = [&] {
      for (size_t i; (i = next.fetch_add(1)) < cases.size();) {
        Scenario sc = cases[i];
        sc.params.setFromText("far.law", law.toStdString(), "--law");
        sc.params.setFromText("near.law", law.toStdString(), "--law");
        runs[i].moving = sc.world.motion.kind != TargetMotion::Kind::Static;
        runs[i].summary = runScenario(sc).summary;
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < std::max(1u, std::thread::hardware_concurrency()); ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    const LawStats st = summarizeBatch(law.toStdString(), runs);
    if (json) {
      all.append(statsJson(st));
      continue;
    }
    QString failures;
    for (const auto& [cause, n] : st.failures) failures += QString("%1=%2 ").arg(QString::fromStdString(cause)).arg(n);
    auto pct = [](int a, int b) { return b ? QString::number(100.0 * a / b, 'f', 1) : QString("-"); };
    out << QString("%1 %2 %3 %4 %5 %6 %7 %8  %9\n")
               .arg(law, -10).arg(st.runs, 5).arg(pct(st.grasped, st.runs), 7)
               .arg(pct(st.static_grasped, st.static_runs), 8).arg(pct(st.moving_grasped, st.moving_runs), 8)
               .arg(st.median_time_to_grasp, 9, 'f', 2).arg(st.p95_time_to_grasp, 9, 'f', 2)
               .arg(st.max_overshoot * 180 / M_PI, 19, 'f', 2).arg(failures.isEmpty() ? "none" : failures);
    out.flush();
  }
  if (json) {
    QJsonObject o;
    o["count"] = int(cases.size());
    o["seed"] = double(opt.seed);
    o["camera"] = QString::fromStdString(base.params.getChoice("sim.camera"));
    o["laws"] = all;
    out << QJsonDocument(o).toJson(QJsonDocument::Compact) << "\n";
  }
  return 0;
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
  parser.addOption({"batch", "Run N randomised scenarios built on SCENARIO (default: the demo) "
                             "and print a table per law (--law may repeat).", "N"});
  parser.addOption({"json", "With --batch: print JSON instead of the table."});
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  const bool batch = parser.isSet("batch");
  QStringList positional = parser.positionalArguments();
  if (batch && positional.isEmpty())
    positional << QString(VISGRASP_RESOURCE_DIR) + "/scenarios/demo.yaml";
  if (positional.size() != 1) return usageError(name, "needs exactly one SCENARIO file");
  if (!batch && !parser.isSet("out")) return usageError(name, "--out DIR is required");

  Scenario sc;
  try {
    sc = loadScenario(positional.first().toStdString());
    if (parser.isSet("camera"))
      sc.params.setFromText("sim.camera", parser.value("camera").toStdString(), "--camera");
    if (parser.isSet("law") && !batch) {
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
  if (batch) {
    BatchOptions opt;
    bool ok = false;
    opt.count = parser.value("batch").toInt(&ok);
    if (!ok || opt.count < 1) return usageError(name, "--batch needs a positive whole number");
    opt.seed = sc.seed;
    for (const QString& law : parser.values("law"))
      if (law != "thesis" && law != "dls" && law != "augmented")
        return usageError(name, "--law must be thesis, dls or augmented");
    return runBatch(sc, opt, parser.values("law"), parser.isSet("json"));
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
         << QString::fromStdString(e.text()).replace('"', "'") << "\"\n";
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
