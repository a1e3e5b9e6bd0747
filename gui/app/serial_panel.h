#pragma once
// The robot serial link panel: port list (refresh), line settings, connect/disconnect, link state
// and statistics, and the decoded traffic monitor. It has no link of its own: Connect opens the
// run's robot on the port (the engine's link, the one connection to the robot; nothing moves
// until Start), and everything it shows is that link's.
#include <QWidget>
#include <optional>

#include "robot/serial_link.h"

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QCheckBox;

namespace visgrasp::app {

// A link state's colour (green streaming, amber on the way, red lost, grey closed).
QString linkStateColour(robot::LinkState s);
// A link state from its name (SerialLink::stateName, as snapshots carry it).
std::optional<robot::LinkState> linkStateFromName(const QString& name);

class SerialPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SerialPanel(QWidget* parent = nullptr);

  // The port named in the port box ("/dev/ttyUSB0", a pty symlink, ...).
  QString port() const;
  void setPort(const QString& port);
  qint32 baud() const;
  // `params` with the line settings shown (link.baud, link.parity, link.stop_bits,
  // link.flow_control): what the engine's robot link opens with.
  ParamSet withLineSettings(ParamSet params) const;

  // Connect / Disconnect: the window opens the run's robot on port() (the engine's link, the one
  // connection to the robot) or lets it go.
  void connectLink();
  void disconnectLink();
  // The run's robot link as the engine reports it (empty port: the run has no serial robot).
  void setRunLink(const QString& port, robot::LinkState state);
  robot::LinkState state() const { return run_port_.isEmpty() ? robot::LinkState::Closed : run_state_; }
  const QString& runPort() const { return run_port_; }
  QString stateText() const;  // the link line, as shown
  QString errorText() const;  // the last port error, as shown (empty: none since connecting)
  // Number of lines in the traffic monitor (tests).
  int trafficLines() const;

  // What the engine's link says (Engine::linkTraffic, linkHello, linkPortError, linkStats).
  void addTraffic(const QString& line);
  void showHello(const robot::HelloAck& hello);
  void showPortError(const QString& message);
  void showStats(const robot::LinkStats& s);

  // Persisted: last port, line settings.
  void saveSettings() const;
  void loadSettings();

 public slots:
  void refreshPorts();

 signals:
  void connectRequested();
  void disconnectRequested();

 private:
  void showState();

  QComboBox* port_ = nullptr;
  QComboBox* baud_ = nullptr;
  QComboBox* parity_ = nullptr;
  QComboBox* stop_bits_ = nullptr;
  QComboBox* flow_ = nullptr;
  QPushButton* connect_ = nullptr;
  QLabel* state_ = nullptr;
  QLabel* error_ = nullptr;
  QString run_port_;  // the run's serial robot (empty: none)
  robot::LinkState run_state_ = robot::LinkState::Closed;
  QLabel* robot_ = nullptr;
  QLabel* stats_ = nullptr;
  QPlainTextEdit* traffic_ = nullptr;
  QCheckBox* monitor_ = nullptr;
};

}  // namespace visgrasp::app
