// visgrasp-cli robot-sim: the simulator's robot as firmware would be, behind a real serial device
// (a pseudo-terminal or a given port), speaking docs/protocol.md, watchdog included.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QTextStream>
#include <QTimer>
#include <cerrno>
#include <cstdio>
#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include "cli_common.h"
#include "command.h"
#include "robot/robot_endpoint.h"
#include "sim/scenario.h"

namespace visgrasp::cli {
namespace {

// Opens a pty master; returns its fd and the slave's path (raw mode), or -1.
int openPty(QString* slave_path) {
  const int fd = posix_openpt(O_RDWR | O_NOCTTY);
  if (fd < 0 || grantpt(fd) != 0 || unlockpt(fd) != 0) return -1;
  char name[128];
  if (ptsname_r(fd, name, sizeof name) != 0) return -1;
  const int slave = ::open(name, O_RDWR | O_NOCTTY);  // raw mode for whoever opens it next
  if (slave >= 0) {
    termios t{};
    if (tcgetattr(slave, &t) == 0) {
      cfmakeraw(&t);
      tcsetattr(slave, TCSANOW, &t);
    }
    ::close(slave);
  }
  *slave_path = QString::fromLocal8Bit(name);
  return fd;
}

int runRobotSim(const QStringList& args) {
  const QString name = "robot-sim";
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Runs the simulator's robot behind a serial device and answers the visgrasp protocol as "
      "firmware would. With --pty, prints the pseudo-terminal's path on the first line.");
  parser.addOption({"pty", "Open a pseudo-terminal (default)."});
  parser.addOption({"port", "Use this serial device instead.", "DEVICE"});
  parser.addOption({"link", "Also make a symlink at PATH to the pty (a stable name to reconnect to).",
                    "PATH"});
  parser.addOption({"scenario", "Scenario whose robot and target to simulate.", "FILE"});
  parser.addOption({"drop", "Share of outgoing frames dropped.", "P", "0"});
  parser.addOption({"corrupt", "Share of outgoing frames with a bit flipped.", "P", "0"});
  parser.addOption({"delay", "Share of outgoing frames delayed 50 ms.", "P", "0"});
  parser.addOption({"silent-after", "Go silent after S seconds.", "S", "0"});
  parser.addOption({"close-after", "Close the port after S seconds.", "S", "0"});
  parser.addOption({"seed", "Seed of the fault injection.", "N", "1"});
  int code = 0;
  if (!parseArgs(parser, name, args, code)) return code;
  auto share = [&](const char* opt, double& out) {
    bool ok = false;
    out = parser.value(opt).toDouble(&ok);
    return ok && out >= 0 && out <= 1;
  };
  robot::EndpointSettings settings;
  if (!share("drop", settings.faults.tx_drop) || !share("corrupt", settings.faults.tx_corrupt) ||
      !share("delay", settings.faults.tx_delay))
    return usageError(name, "--drop, --corrupt and --delay need a share between 0 and 1");
  settings.faults.close_after_s = parser.value("close-after").toDouble();
  settings.faults.seed = parser.value("seed").toULongLong();
  settings.firmware = "visgrasp-robot-sim";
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
  robot::RobotEndpoint endpoint(settings);
  QString error, path;
  if (parser.isSet("port")) {
    path = parser.value("port");
    if (!endpoint.openSerial(path, 115200, &error)) {
      QTextStream(stderr) << "visgrasp-cli robot-sim: " << error << "\n";
      return 1;
    }
  } else {
    const int fd = openPty(&path);
    if (fd < 0 || !endpoint.attachFd(fd, true)) {
      QTextStream(stderr) << "visgrasp-cli robot-sim: cannot open a pseudo-terminal: "
                          << strerror(errno) << "\n";
      return 1;
    }
  }
  if (parser.isSet("link")) {
    const QString link = parser.value("link"), tmp = link + ".tmp";
    QFile::remove(tmp);
    if (!QFile::link(path, tmp) || ::rename(tmp.toLocal8Bit(), link.toLocal8Bit()) != 0) {
      QTextStream(stderr) << "visgrasp-cli robot-sim: cannot make the link " << link << "\n";
      return 1;
    }
  }
  QTextStream out(stdout);
  out << path << "\n";
  out.flush();

  World world(sc.world);
  QObject::connect(&endpoint, &robot::RobotEndpoint::velocityApplied,
                   [&](const robot::VelocityCommand& u) { world.command(visgrasp::Command(u.v, u.w, u.dtheta1, u.dtheta2)); });
  QObject::connect(&endpoint, &robot::RobotEndpoint::motorsStopped,
                   [&](robot::StopReason, std::uint32_t) { world.command(visgrasp::Command::Zero()); });
  QObject::connect(&endpoint, &robot::RobotEndpoint::gripperCommanded,
                   [&](robot::GripperAction a, std::uint32_t) { world.gripper(a == robot::GripperAction::Close); });
  QObject::connect(&endpoint, &robot::RobotEndpoint::transportClosed, &app, &QCoreApplication::quit);

  QElapsedTimer clock;
  clock.start();
  double simulated = 0;
  QTimer physics;
  physics.setTimerType(Qt::PreciseTimer);
  QObject::connect(&physics, &QTimer::timeout, [&] {
    const double now = clock.nsecsElapsed() * 1e-9;
    while (simulated + 0.005 <= now) {  // the world in 5 ms steps, in step with the wall clock
      world.step(0.005);
      simulated += 0.005;
    }
    const RobotSensors& s = world.sensors();
    robot::RobotState st;
    st.time_us = std::uint32_t(std::llround(simulated * 1e6));
    st.left_ticks = std::int32_t(s.wheel_counts[0]);
    st.right_ticks = std::int32_t(s.wheel_counts[1]);
    st.theta1 = float(s.arm.theta1);
    st.theta2 = float(s.arm.theta2);
    st.faults = s.joint_fault ? robot::kFaultJointLimit : 0;
    switch (s.gripper) {
      case GripperState::Open: st.gripper = robot::GripperState::Open; break;
      case GripperState::Closed: st.gripper = robot::GripperState::Closed; break;
      case GripperState::Holding: st.gripper = robot::GripperState::Holding; break;
      default: st.gripper = robot::GripperState::Moving; break;
    }
    endpoint.setMeasuredState(st);
    if (silent_after > 0 && now > silent_after) endpoint.setSilent(true);
  });
  physics.start(5);
  return app.exec();
}

const Registrar reg("robot-sim", "The simulated robot behind a serial port or a pty",
                    runRobotSim);

}  // namespace
}  // namespace visgrasp::cli
