// visgrasp: the operator and tuning window. With no arguments it opens on the simulator's demo
// scenario, running. --screenshot FILE --quit-after SECONDS saves a picture of the window.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLocale>
#include <QSettings>
#include <QTimer>
#include <QTranslator>
#include <cstdio>
#include <cstring>
#include <memory>

#include "app/engine_host.h"
#include "app/main_window.h"
#include "app/source_dialog.h"
#include "app/translation.h"
#include "runtime/termination.h"
#include "visgrasp_paths.h"

namespace {

// Prints the engine's tick statistics since the first tick: ticks, seconds, ticks/s.
struct RateMeter {
  long first_tick = -1, last_tick = -1;
  QElapsedTimer clock;
  double last_seen = 0;  // s since the first tick, when the last one was seen
  void see(const visgrasp::SnapshotPtr& s) {
    if (!s) return;
    if (first_tick < 0) {
      first_tick = s->tick;
      clock.start();
    }
    last_tick = s->tick;
    last_seen = clock.nsecsElapsed() * 1e-9;
  }
  void print(const char* mode) const {
    const double secs = last_seen;
    const long n = last_tick - first_tick;
    std::printf("%s: %ld ticks in %.3f s = %.2f ticks/s\n", mode, n, secs,
                secs > 0 ? n / secs : 0.0);
    std::fflush(stdout);
  }
};

// --help and --version need no display: they are answered before the QApplication exists.
bool onlyHelp(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    for (const char* h : {"-h", "--help", "-?", "--help-all", "-v", "--version"})
      if (std::strcmp(argv[i], h) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::unique_ptr<QCoreApplication> core;
  if (onlyHelp(argc, argv))
    core = std::make_unique<QCoreApplication>(argc, argv);
  else
    core = std::make_unique<QApplication>(argc, argv);
  QCoreApplication& app = *core;
  QCoreApplication::setOrganizationName("visgrasp");
  QCoreApplication::setApplicationName("visgrasp");
  QCoreApplication::setApplicationVersion(QStringLiteral(VISGRASP_VERSION));

  QCommandLineParser parser;
  parser.setApplicationDescription("visgrasp: the operator and tuning window");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot("screenshot", "Save a picture of the window to FILE.png.",
                                      "FILE");
  const QCommandLineOption quit_after("quit-after", "Quit after SECONDS (screenshot then).",
                                      "SECONDS");
  const QCommandLineOption scenario("scenario", "Simulator scenario FILE (default: the demo).",
                                    "FILE");
  const QCommandLineOption source("source", "Frame source URI (sim:FILE, camera:N, run:DIR...).",
                                  "URI");
  const QCommandLineOption robot("robot", "Robot URI: sim or serial:DEVICE.", "URI");
  const QCommandLineOption lang("lang",
                                "Language: en or zh_TW (default: settings, then the "
                                "system locale).",
                                "LANG");
  const QCommandLineOption pace("pace", "realtime (default) or fast (as fast as possible).", "PACE",
                                "realtime");
  const QCommandLineOption headless("headless",
                                    "No window: run the engine alone (with "
                                    "--quit-after and --print-rate, for comparison).");
  const QCommandLineOption print_rate("print-rate", "Print the engine's tick rate at exit.");
  const QCommandLineOption record("record", "Record the run into DIR from the start.", "DIR");
  parser.addOptions(
      {screenshot, quit_after, scenario, source, robot, lang, pace, headless, print_rate, record});
  parser.process(app);

  const bool shot = parser.isSet(screenshot);
  const bool scripted = shot || parser.isSet(quit_after) || parser.isSet(headless);
  QTranslator translator, qt_translator;
  const QString language = visgrasp::app::chooseLanguage(
      parser.isSet(lang) ? parser.value(lang) : QSettings().value("language").toString(),
      QLocale::system().name());
  if (!visgrasp::app::loadTranslation(translator, language))
    std::fprintf(stderr, "visgrasp: no translation for language '%s'; using English\n",
                 qPrintable(language));
  else
    QApplication::installTranslator(&translator);
  if (visgrasp::app::loadQtTranslation(qt_translator, language))
    QApplication::installTranslator(&qt_translator);
  else
    std::fprintf(stderr, "visgrasp: Qt's own strings stay English (no qtbase_%s.qm; Debian: "
                 "qt6-translations-l10n)\n", qPrintable(language));

  visgrasp::app::WindowOptions options;
  if (parser.isSet(source))
    options.source = parser.value(source);
  else if (parser.isSet(scenario))
    options.source = "sim:" + QFileInfo(parser.value(scenario)).absoluteFilePath();
  else if (scripted)
    options.source = "sim:" + visgrasp::app::demoScenario();  // reproducible pictures
  if (parser.isSet(robot))
    options.robot = parser.value(robot);
  else if (scripted)
    options.robot = "sim";
  const QString p = parser.value(pace).toLower();
  if (p != "realtime" && p != "fast") {
    std::fprintf(stderr, "visgrasp: --pace must be realtime or fast, not '%s'\n", qPrintable(p));
    return 2;
  }
  options.pace = p == "fast" ? visgrasp::Pace::Fast : visgrasp::Pace::RealTime;
  // Scripted runs (screenshots, measurements) neither read nor change the user's settings.
  options.persist = !scripted;
  options.record = parser.value(record);

  double seconds = 0;
  if (parser.isSet(quit_after)) {
    bool ok = false;
    seconds = parser.value(quit_after).toDouble(&ok);
    if (!ok || seconds <= 0) {
      std::fprintf(stderr, "visgrasp: --quit-after needs a positive number of seconds\n");
      return 2;
    }
  }
  RateMeter meter;
  // SIGINT, SIGTERM, SIGHUP: the robot is stopped (e-stop now; the engine's close at exit
  // writes a last Stop to the robot), the recording is closed, then the application quits.
  visgrasp::runtime::TerminationSignals signal_watcher;
  auto onSignal = [](visgrasp::app::EngineHost& host, int sig) {
    std::fprintf(stderr, "visgrasp: %s: stopping the robot and quitting\n",
                 visgrasp::runtime::TerminationSignals::name(sig));
    host.engine()->emergencyStop();
    host.stopRecording();
    QApplication::quit();
  };

  if (parser.isSet(headless)) {
    // The same engine thread and snapshot traffic, without a window (the tick-rate baseline).
    visgrasp::app::EngineHost host;
    QObject::connect(&signal_watcher, &visgrasp::runtime::TerminationSignals::received, &app,
                     [&](int sig) { onSignal(host, sig); });
    QObject::connect(
        host.engine(), &visgrasp::Engine::snapshotReady, &app,
        [&] { meter.see(host.engine()->latest()); }, Qt::QueuedConnection);
    QObject::connect(
        host.engine(), &visgrasp::Engine::failed, &app,
        [](const QString& m) { std::fprintf(stderr, "visgrasp: %s\n", qPrintable(m)); },
        Qt::QueuedConnection);
    host.open(options.source.isEmpty() ? "sim:" + visgrasp::app::demoScenario() : options.source,
              options.robot.isEmpty() ? "sim" : options.robot, options.pace, true, options.record);
    QTimer::singleShot(int((seconds > 0 ? seconds : 10) * 1000), &app, &QApplication::quit);
    const int rc = app.exec();
    if (parser.isSet(print_rate)) meter.print("headless");
    return rc;
  }

  visgrasp::app::MainWindow window(options);
  QObject::connect(&signal_watcher, &visgrasp::runtime::TerminationSignals::received, &window,
                   [&](int sig) { onSignal(window.host(), sig); });
  QObject::connect(
      window.engine(), &visgrasp::Engine::snapshotReady, &app,
      [&] { meter.see(window.shownSnapshot()); }, Qt::QueuedConnection);
  window.show();
  if (seconds > 0) {
    const QString file = parser.value(screenshot);
    QTimer::singleShot(int(seconds * 1000), &window, [&, file] {
      if (!file.isEmpty()) {
        window.redraw();
        if (!window.grab().save(file)) {
          std::fprintf(stderr, "visgrasp: cannot write %s\n", qPrintable(file));
          QApplication::exit(1);
          return;
        }
      }
      QApplication::quit();
    });
  }
  const int rc = app.exec();
  if (parser.isSet(print_rate)) meter.print("window");
  return rc;
}
