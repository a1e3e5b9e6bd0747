// visgrasp-cli robot-sim: the robot's firmware core (firmware/, docs/firmware.md) on the
// simulator's world as its board, behind a real serial device (a pseudo-terminal or a given port),
// speaking docs/protocol.md, watchdog included; fault injection outside the core.
#include <QCoreApplication>
#include <QFile>
#include <QTextStream>
#include <cstdio>

#include "cli_common.h"
#include "command.h"
#include "runtime/sim_firmware.h"
#include "runtime/termination.h"
#include "sim/scenario.h"
#include "visgrasp_paths.h"

namespace visgrasp::cli {
namespace {

int runRobotSim(const QStringList& args) {
  const QString name = "robot-sim";
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Runs the simulator's robot behind a serial device and answers the visgrasp protocol as "
      "firmware would. With --pty, prints the pseudo-terminal's path on the first line.");
  parser.addOption({"pty", "Open a pseudo-terminal (default)."});
  parser.addOption({"port", "Use this serial device instead.", "DEVICE"});
  parser.addOption(
      {"link", "Also make a symlink at PATH to the pty (a stable name to reconnect to).", "PATH"});
  parser.addOption({"scenario", "Scenario whose robot and target to simulate.", "FILE"});
  parser.addOption({"drop", "Share of outgoing frames dropped.", "P", "0"});
  parser.addOption({"corrupt", "Share of outgoing frames with a bit flipped.", "P", "0"});
  parser.addOption(
      {"corrupt-rx", "Share of incoming frames with a bit flipped before decoding.", "P", "0"});
  parser.addOption({"delay", "Share of outgoing frames delayed 50 ms.", "P", "0"});
  parser.addOption({"silent-after", "Go silent after S seconds.", "S", "0"});
  parser.addOption({"close-after", "Close the port after S seconds.", "S", "0"});
  parser.addOption({"seed", "Seed of the fault injection.", "N", "1"});
  parser.addOption({"keep-world",
                    "Keep the world and the robot clock when a new host says Hello (by default "
                    "a new host gets the scenario's start and a clock from 0)."});
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  auto share = [&](const char* opt, double& out) {
    bool ok = false;
    out = parser.value(opt).toDouble(&ok);
    return ok && out >= 0 && out <= 1;
  };
  robot::EndpointSettings settings;
  if (!share("drop", settings.faults.tx_drop) || !share("corrupt", settings.faults.tx_corrupt) ||
      !share("delay", settings.faults.tx_delay) || !share("corrupt-rx", settings.faults.rx_corrupt))
    return usageError(name,
                      "--drop, --corrupt, --corrupt-rx and --delay need a share between 0 and 1");
  settings.faults.close_after_s = parser.value("close-after").toDouble();
  settings.faults.seed = parser.value("seed").toULongLong();
  settings.firmware = "robot-sim";  // at most 16 bytes (HelloAck)
  const double silent_after = parser.value("silent-after").toDouble();

  Scenario sc;
  try {
    sc = loadScenario(parser.isSet("scenario")
                          ? parser.value("scenario").toStdString()
                          : std::string(VISGRASP_RESOURCE_DIR) + "/scenarios/demo.yaml");
  } catch (const ConfigError& e) {
    QTextStream(stderr) << "visgrasp-cli robot-sim: " << e.what() << "\n";
    return 2;
  }

  int argc = 1;
  char arg0[] = "visgrasp-cli";
  char* argv[] = {arg0, nullptr};
  QCoreApplication app(argc, argv);
  // SIGINT, SIGTERM and SIGHUP end robot-sim cleanly (motors stopped, pty closed).
  runtime::TerminationSignals termination;
  if (!termination.ok()) {
    QTextStream(stderr) << "visgrasp-cli robot-sim: "
                        << QCoreApplication::translate("visgrasp::cli", "cannot catch signals")
                        << "\n";
    return 1;
  }
  SimFirmware firmware(sc.world, settings);
  firmware.setKeepWorld(parser.isSet("keep-world"));
  robot::RobotEndpoint& endpoint = firmware.endpoint();
  QString error, path;
  if (parser.isSet("port")) {
    path = parser.value("port");
    if (!endpoint.openSerial(path, 115200, &error)) {
      QTextStream(stderr) << "visgrasp-cli robot-sim: " << error << "\n";
      return 1;
    }
  } else if (!endpoint.openPty(&path, &error)) {
    QTextStream(stderr) << "visgrasp-cli robot-sim: " << error << "\n";
    return 1;
  }
  const QString link = parser.value("link");
  if (!link.isEmpty()) {
    const QString tmp = link + ".tmp";
    QFile::remove(tmp);
    if (!QFile::link(path, tmp) || ::rename(tmp.toLocal8Bit(), link.toLocal8Bit()) != 0) {
      QTextStream(stderr) << "visgrasp-cli robot-sim: cannot make the link " << link << "\n";
      return 1;
    }
  }
  QTextStream out(stdout);
  out << path << "\n";
  out.flush();
  QObject::connect(&endpoint, &robot::RobotEndpoint::transportClosed, &app,
                   &QCoreApplication::quit);
  QObject::connect(&termination, &runtime::TerminationSignals::received, &app, [&](int sig) {
    QTextStream(stderr) << "visgrasp-cli robot-sim: "
                        << QCoreApplication::translate("visgrasp::cli",
                                                       "%1: motors stopped, port closed")
                               .arg(runtime::TerminationSignals::name(sig))
                        << "\n";
    endpoint.close();  // stops the motors, closes the pty; transportClosed quits the loop
  });
  firmware.setSilentAfter(silent_after);
  firmware.start();
  const int result = app.exec();
  endpoint.close();
  // The link goes with the pty it names (unless another robot-sim re-pointed it meanwhile).
  if (!link.isEmpty() && QFile::symLinkTarget(link) == path) QFile::remove(link);
  return result;
}

const Registrar reg("robot-sim", "The simulated robot behind a serial port or a pty", runRobotSim);

}  // namespace
}  // namespace visgrasp::cli
