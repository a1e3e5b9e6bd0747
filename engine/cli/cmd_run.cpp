// visgrasp-cli run: the engine headless, on any frame source, with a robot, optionally recording.
#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <cmath>

#include "cli_common.h"
#include "command.h"
#include "runtime/engine.h"
#include "runtime/termination.h"

namespace visgrasp::cli {
namespace {

int runRun(const QStringList& args) {
  const QString name = "run";
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Runs the engine without a window: frames from --source, commands to --robot, one tick "
      "per frame; prints each behaviour event and, at the end, a JSON summary line.");
  parser.addOption({"source",
                    "Frame source: sim:SCENARIO, file:VIDEO, images:DIR, camera:N, "
                    "gst:PIPELINE or run:DIR.",
                    "URI"});
  parser.addOption({"robot",
                    "Robot: sim (the simulator of a sim: source), serial:DEVICE (a robot, or "
                    "visgrasp-cli robot-sim, behind a serial port) or none.",
                    "ROBOT", "sim"});
  parser.addOption({"record", "Record the run into this folder.", "DIR"});
  parser.addOption({"duration", "Stop after this many seconds of engine time.", "S", "60"});
  parser.addOption({"realtime", "Tick at the source's frame rate instead of as fast as possible."});
  parser.addOption({"param", "Override a declared parameter (repeatable).", "KEY=VALUE"});
  parser.addOption({"auto-resume",
                    "After a link loss, a new robot session or a robot fault, resume by itself "
                    "once the robot streams fresh states again. Default: the run ends held "
                    "(there is no operator to press Start)."});
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  if (!parser.isSet("source")) return usageError(name, "--source URI is required");
  bool ok = false;
  const double duration = parser.value("duration").toDouble(&ok);
  if (!ok || !(duration > 0)) return usageError(name, "--duration needs a positive number (s)");
  ParamSet params;
  try {
    for (const QString& a : parser.values("param")) params.applyOverride(a.toStdString());
  } catch (const ConfigError& e) {
    return usageError(name, QString::fromStdString(e.what()));
  }

  int argc = 1;
  char arg0[] = "visgrasp-cli";
  char* argv[] = {arg0, nullptr};
  QCoreApplication app(argc, argv);
  Engine engine;
  QTextStream out(stdout), err(stderr);
  QString failure;
  QObject::connect(&engine, &Engine::failed, [&](const QString& m) {
    failure = m;
    err << "visgrasp-cli run: " << m << "\n";
    err.flush();
  });
  QObject::connect(&engine, &Engine::engineEvent,
                   [&](double t, const QString& kind, const QString& text) {
                     out << QString::number(t, 'f', 3) << " " << kind << ": " << text << "\n";
                     out.flush();
                   });
  QString outcome = "running";
  QObject::connect(&engine, &Engine::finished, [&](const QString& o) { outcome = o; });
  // Told to exit (Ctrl-C, SIGTERM, SIGHUP): the robot stops, the recording closes, then we go.
  runtime::TerminationSignals termination;
  int interrupted = 0;
  QObject::connect(&termination, &runtime::TerminationSignals::received, [&](int signo) {
    if (interrupted) return;
    interrupted = signo;
    err << "visgrasp-cli run: " << runtime::TerminationSignals::name(signo)
        << ": stopping the robot\n";
    err.flush();
    engine.emergencyStop();
    outcome = QStringLiteral("interrupted");
    engine.stopRun();
    app.quit();
  });
  const bool auto_resume = parser.isSet("auto-resume");
  engine.setAutoResume(auto_resume);
  if (!auto_resume) {
    // Nobody can press Start here: a hold ends the run, the robot at rest.
    QObject::connect(&engine, &Engine::held, [&](const QString& why) {
      if (outcome != "running") return;
      outcome = QStringLiteral("held");
      err << "visgrasp-cli run: held (" << why
          << "); the run ends here (--auto-resume resumes by itself)\n";
      err.flush();
      engine.stopRun();
      app.quit();
    });
  }
  if (!params.modified().empty()) engine.setParams(params);
  const Pace pace = parser.isSet("realtime") ? Pace::RealTime : Pace::Fast;
  if (!engine.open(parser.value("source"), parser.value("robot"), pace)) return 1;
  if (parser.isSet("record") && !engine.startRecording(parser.value("record"))) return 1;
  long ticks = 0;
  if (pace == Pace::Fast) {
    ticks = engine.runFor(duration);
  } else {
    engine.start();
    QObject::connect(&engine, &Engine::finished, &app, &QCoreApplication::quit);
    QTimer::singleShot(int(duration * 1000), &app, &QCoreApplication::quit);
    app.exec();
  }
  engine.stopRun();
  const SnapshotPtr last = engine.latest();
  if (last) ticks = last->tick + 1;
  QJsonObject summary;
  summary["outcome"] = outcome;
  summary["ticks"] = double(ticks);
  summary["time_s"] = last ? last->record.time : 0.0;
  summary["frames_dropped"] = last ? double(last->frames_dropped) : 0.0;
  if (last && std::isfinite(last->record.target_distance))
    summary["final_distance_m"] = last->record.target_distance;
  if (last && parser.value("robot").startsWith("serial:")) {
    const robot::LinkStats& l = last->link_stats;
    summary["link"] = QJsonObject{{"state", last->link_state},
                                  {"frames_sent", double(l.frames_sent)},
                                  {"frames_received", double(l.frames_received)},
                                  {"bad_frames", double(l.resyncs)},
                                  {"crc_errors", double(l.crc_errors)},
                                  {"dropped", double(l.dropped)},
                                  {"reconnects", double(l.reconnects)}};
  }
  out << QJsonDocument(summary).toJson(QJsonDocument::Compact) << "\n";
  out.flush();
  engine.close();  // the robot's line: a last Stop, on the wire before the port closes
  if (interrupted) return 128 + interrupted;
  return failure.isEmpty() ? 0 : 1;
}

const Registrar reg("run", "Run the engine headless on a frame source and a robot", runRun);

}  // namespace
}  // namespace visgrasp::cli
