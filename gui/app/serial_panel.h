#pragma once
// The robot serial link panel: port list (refresh), line settings, connect/disconnect, link state
// and statistics, and the decoded traffic monitor. It drives its own SerialLink (GUI thread) to
// check a robot's link; when a run starts on that port the panel hands the port to the engine.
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
  ~SerialPanel() override;

  // The port named in the port box ("/dev/ttyUSB0", a pty symlink, ...).
  QString port() const;
  void setPort(const QString& port);
  qint32 baud() const;
  // The line settings shown, with the link.* timing parameters of `params`.
  robot::LinkSettings settings(const ParamSet& params) const;
  // Uses these link.* parameters (watchdog, heartbeat...) for the next connect.
  void setParams(const ParamSet& params) { params_ = params; }

  void connectLink();
  void disconnectLink();
  robot::SerialLink& link() { return link_; }
  robot::LinkState state() const { return link_.state(); }
  // Number of lines in the traffic monitor (tests).
  int trafficLines() const;
  // The state shown: the panel's own link, or (when that is closed) the run's link on `port`
  // (empty port: the run has no serial robot).
  void setRunLink(const QString& port, robot::LinkState state);
  robot::LinkState shownState() const;
  QString stateText() const;  // the link line, as shown
  QString errorText() const;  // the last port error, as shown (empty: none since connecting)

  // Persisted: last port, baud.
  void saveSettings() const;
  void loadSettings();

 public slots:
  void refreshPorts();

 signals:
  void linkStateChanged(const QString& name, visgrasp::robot::LinkState state);

 private:
  void showState();
  void showStats(const robot::LinkStats& s);

  robot::SerialLink link_;
  ParamSet params_;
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
