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

#include "batch_report.h"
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
  o["frames_dropped"] = double(s.frames_dropped);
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


// Runs every scenario of the shard (index % shards == shard - 1; all of them for 1/1) of the batch
// makeBatch(base, opt) drew with every law on all cores; prints one table row per law, or the
// report as JSON (with every run).
int runBatch(const Scenario& base, const std::vector<Scenario>& all_cases,
             const BatchOptions& opt, QStringList laws, bool json, int shard, int shards) {
  if (laws.isEmpty()) laws << QString::fromStdString(base.params.getChoice("far.law"));
  std::vector<int> mine;
  for (int i = 0; i < int(all_cases.size()); ++i)
    if (i % shards == shard - 1) mine.push_back(i);
  QTextStream out(stdout);
  std::vector<LawRuns> reports;
  if (!json) out << batchTableHeader();
  for (const QString& law : laws) {
    std::vector<BatchRun> runs(mine.size());
    std::atomic<size_t> next{0};
    auto worker = [&] {
      for (size_t k; (k = next.fetch_add(1)) < mine.size();) {
        Scenario sc = all_cases[size_t(mine[k])];
        sc.params.setFromText("far.law", law.toStdString(), "--law");
        sc.params.setFromText("near.law", law.toStdString(), "--law");
        runs[k].index = mine[k];
        runs[k].moving = sc.world.motion.kind != TargetMotion::Kind::Static;
        runs[k].summary = runScenario(sc).summary;
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < std::max(1u, std::thread::hardware_concurrency()); ++t)
      pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    LawRuns report{law, {}};
    for (size_t k = 0; k < mine.size(); ++k)
      report.runs.push_back(runJson(all_cases[size_t(mine[k])], runs[k]));
    if (!json) {
      out << batchTableRow(lawStats(report));
      out.flush();
    }
    reports.push_back(std::move(report));
  }
  if (json) {
    BatchInfo info{int(all_cases.size()), double(opt.seed),
                   QString::fromStdString(base.params.getChoice("sim.camera")),
                   mismatchName(opt.mismatch), mismatchName(opt.lookLevel()), {}};
    for (const std::string& a : opt.params) info.params << QString::fromStdString(a);
    QJsonObject o = batchJson(info, reports);
    if (shards > 1) o["shard"] = QString("%1/%2").arg(shard).arg(shards);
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
  parser.addOption({"param", "Override a declared parameter (repeatable; with --batch on every "
                             "run, after its world is drawn).", "KEY=VALUE"});
  parser.addOption({"no-figures", "Skip the PNG figures."});
  parser.addOption({"batch", "Run N randomised scenarios built on SCENARIO (default: the demo) "
                             "and print a table per law (--law may repeat).", "N"});
  parser.addOption({"json", "With --batch: print JSON (the table's figures and every run) "
                            "instead of the table."});
  parser.addOption({"mismatch", "With --batch: how far each run's true world is from the model "
                                "(docs/simulator.md).", "none|realistic|harsh"});
  parser.addOption({"look", "With --batch: the rendered camera's look drawn per run (default: "
                            "none with --mismatch none, else realistic; docs/simulator.md).",
                    "none|realistic|harsh"});
  parser.addOption({"run", "With --batch and --out: run only the batch's run I (from 0) into the "
                           "run folder, as a single simulate does (a failure's telemetry).", "I"});
  parser.addOption({"shard", "With --batch: run only the K-th of M disjoint slices of the batch "
                             "(the runs an unsharded batch would draw); combine with batch-merge.",
                    "K/M"});
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  const bool batch = parser.isSet("batch");
  QStringList positional = parser.positionalArguments();
  if (batch && positional.isEmpty())
    positional << QString(VISGRASP_RESOURCE_DIR) + "/scenarios/demo.yaml";
  if (positional.size() != 1) return usageError(name, "needs exactly one SCENARIO file");
  const bool one_of_batch = batch && parser.isSet("run");
  if ((!batch || one_of_batch) && !parser.isSet("out"))
    return usageError(name, "--out DIR is required");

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
    auto level = [&](const char* option) -> std::optional<Mismatch> {
      const QString v = parser.value(option);
      if (v == "none") return Mismatch::None;
      if (v == "realistic") return Mismatch::Realistic;
      if (v == "harsh") return Mismatch::Harsh;
      return std::nullopt;
    };
    if (parser.isSet("mismatch")) {
      if (!level("mismatch")) return usageError(name, "--mismatch must be none, realistic or harsh");
      opt.mismatch = *level("mismatch");
    }
    if (parser.isSet("look")) {
      if (!level("look")) return usageError(name, "--look must be none, realistic or harsh");
      opt.look = level("look");
    }
    // With --run I a key of the world the mismatch draws may change that one run (a failure's
    // cause); a whole batch refuses it (makeBatch).
    std::vector<std::string> world_params;
    for (const QString& a : parser.values("param")) {
      const std::string s = a.toStdString();
      const bool world = drawnByBatch(s.substr(0, s.find('=')), opt);
      (one_of_batch && world ? world_params : opt.params).push_back(s);
    }
    int shard = 1, shards = 1;
    if (parser.isSet("shard")) {
      const QStringList km = parser.value("shard").split('/');
      bool ok1 = false, ok2 = false;
      if (km.size() == 2) shard = km[0].toInt(&ok1), shards = km[1].toInt(&ok2);
      if (!ok1 || !ok2 || shards < 1 || shard < 1 || shard > shards)
        return usageError(name, "--shard needs K/M with 1 <= K <= M, e.g. 2/4");
      if (!parser.isSet("json"))
        return usageError(name, "--shard needs --json (merge the shards with batch-merge)");
    }
    std::vector<Scenario> cases;
    try {
      cases = makeBatch(sc, opt);
    } catch (const ConfigError& e) {
      QTextStream(stderr) << "visgrasp-cli simulate: " << e.what() << "\n";
      return 2;
    }
    if (!one_of_batch)
      return runBatch(sc, cases, opt, parser.values("law"), parser.isSet("json"), shard, shards);
    const int index = parser.value("run").toInt(&ok);
    if (!ok || index < 0 || index >= int(cases.size()))
      return usageError(name, QString("--run needs a run of the batch, 0 to %1").arg(cases.size() - 1));
    sc = cases[size_t(index)];
    try {
      for (const std::string& a : world_params) sc.params.applyOverride(a);
      if (!world_params.empty()) finalizeScenario(sc);  // the changed world, its goal taught in it
    } catch (const ConfigError& e) {
      QTextStream(stderr) << "visgrasp-cli simulate: " << e.what() << "\n";
      return 2;
    }
    if (parser.isSet("law")) {
      sc.params.setFromText("far.law", parser.value("law").toStdString(), "--law");
      sc.params.setFromText("near.law", parser.value("law").toStdString(), "--law");
    }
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
