#pragma once
// Host end of the robot serial link (protocol v1, docs/protocol.md): owns the port, handshakes,
// streams commands at the control rate through a bounded queue, watches the robot's state
// stream, and reconnects by itself when the port or the robot comes back.
//
// Thread affinity: a SerialLink and everything in it (port, timers, queue) belong to the thread
// it lives in (create it there, or moveToThread() before open()); call its methods only from
// that thread (from others: QMetaObject::invokeMethod). snapshot(), stateName() and
// availablePorts() may be called from any thread. Signals reach other threads queued.
#include <QElapsedTimer>
#include <QMutex>
#include <QObject>
#include <QSerialPort>
#include <QSerialPortInfo>
#include <QTimer>
#include <deque>
#include <optional>

#include "config/params.h"
#include "control/kinematics.h"
#include "robot/protocol.h"

namespace visgrasp::robot {

// Settings of one link; fromParams() reads the link.* parameters (engine/config/link_params.cpp).
struct LinkSettings {
  QString port;  // "ttyUSB0", "/dev/ttyACM0", "/dev/serial/by-id/...", or a symlink to a pty
  qint32 baud = 115200;
  QSerialPort::Parity parity = QSerialPort::NoParity;
  QSerialPort::StopBits stop_bits = QSerialPort::OneStop;
  QSerialPort::FlowControl flow_control = QSerialPort::NoFlowControl;
  int watchdog_timeout_ms = 500;       // no State for this long: Lost
  int reconnect_interval_ms = 500;     // re-open / repeat Hello period
  int queue_length = 8;                // write queue bound, frames
  int heartbeat_period_ms = 100;       // heartbeat when nothing was sent for this long
  int robot_command_timeout_ms = 250;  // asked for in Hello; idle-stop delay on the host side
  int state_period_ms = 20;            // asked for in Hello
  static LinkSettings fromParams(const ParamSet& p, const QString& port);
};

enum class LinkState { Closed, Opening, Handshaking, Streaming, Lost, Reconnecting };

struct LinkStats {
  quint64 frames_sent = 0, bytes_sent = 0;
  quint64 frames_received = 0, bytes_received = 0;
  quint64 crc_errors = 0, malformed = 0, oversize = 0, unknown = 0;  // unknown: type or version
  quint64 resyncs = 0;          // bad frames skipped (sum of the four above)
  quint64 dropped = 0;          // queued velocity/heartbeat frames dropped before sending
  quint64 rx_seq_gaps = 0;      // robot frames missing according to their seq counter
  quint64 rx_out_of_order = 0;  // robot frames older than the newest seen (late states ignored)
  quint64 reconnects = 0;       // successful re-opens of the port after a loss
  bool operator==(const LinkStats&) const = default;
};

// What a wrapper (the engine's serial Robot) needs each tick; safe to read from any thread.
struct LinkSnapshot {
  LinkState state = LinkState::Closed;
  std::optional<HelloAck> hello;       // capabilities of the robot, once handshaken
  std::optional<RobotState> robot;     // last state received
  qint64 robot_state_received_ns = 0;  // SerialLink::nowNs() (steady clock) at reception
  LinkStats stats;                     // refreshed at most every 100 ms
};

class SerialLink : public QObject {
  Q_OBJECT

 public:
  explicit SerialLink(QObject* parent = nullptr);
  ~SerialLink() override;

  static QList<QSerialPortInfo> availablePorts();
  static QString stateName(LinkState s);  // translated (tr)

  // Opens (or re-opens) the port and starts the handshake. Never blocks; a port that cannot be
  // opened now is retried every reconnect interval (state Reconnecting).
  void open(const LinkSettings& settings);
  // Sends a last Stop (best effort), closes the port, state Closed.
  void close();

  // Velocity command u = [v_B, w_B, dtheta1, dtheta2] with its sequence (the engine's tick).
  // Queued only while Streaming; a non-finite u sends Stop instead. Returns whether it was queued.
  bool sendVelocity(const Command& u, std::uint32_t seq);
  bool sendGripper(GripperAction action, std::uint32_t seq);
  // Never dropped: jumps the queue and removes queued velocity commands. False if no port.
  bool sendStop(std::uint32_t seq);

  LinkState state() const { return state_; }
  const LinkSettings& settings() const { return settings_; }
  LinkStats stats() const;
  LinkSnapshot snapshot() const;  // thread-safe
  // Steady clock (ns) used by snapshot().robot_state_received_ns.
  static qint64 nowNs();

 signals:
  void linkStateChanged(visgrasp::robot::LinkState state, const QString& name);
  void stateReceived(const visgrasp::robot::RobotState& state);
  void helloReceived(const visgrasp::robot::HelloAck& capabilities);
  void errorReceived(int code, const QString& text);  // Error messages from the robot
  void portError(const QString& message);  // port errors, once each until the port opens again
  void statsChanged(const visgrasp::robot::LinkStats& stats);  // at most every 100 ms
  // Traffic monitor: one line per frame, "TX VEL #12 seq=40 v=..." or "RX STATE #3 ...";
  // formatted only while something is connected.
  void trafficLine(const QString& line);

 private:
  void tryOpen();
  void onPortError(QSerialPort::SerialPortError error);  // every port error goes through here
  void onReadyRead();
  void onRetryTimer();
  void onWatchdog();
  void onHeartbeatTimer();
  void beginHandshake();
  void enterStreaming();
  void handleFrame(const Frame& f);
  void enqueue(const Message& m);
  void pump();
  void setState(LinkState s);
  void scheduleStats();
  void publishStats();
  void closePort();
  bool tracing() const;

  LinkSettings settings_;
  LinkState state_ = LinkState::Closed;
  QSerialPort port_{this};
  QTimer retry_timer_{this};      // Reconnecting: re-open; Handshaking/Lost: repeat Hello
  QTimer watchdog_{this};         // single shot, restarted by every State
  QTimer heartbeat_timer_{this};  // heartbeat and host-side idle stop
  QTimer stats_timer_{this};      // coalesces statsChanged
  Decoder decoder_;
  std::deque<Message> queue_;
  std::uint16_t tx_seq_ = 0;
  std::optional<std::uint16_t> last_rx_seq_;
  QElapsedTimer since_tx_, since_velocity_;
  bool idle_stop_sent_ = true;
  std::uint32_t last_command_seq_ = 0;
  int unanswered_hellos_ = 0;
  bool was_streaming_ = false;  // for counting reconnects
  QString last_port_error_;     // portError is emitted when this changes
  LinkStats stats_;
  DecoderStats decoder_base_;  // decoder counters already folded into stats_

  mutable QMutex snapshot_mutex_;
  LinkSnapshot snapshot_;  // guarded by snapshot_mutex_
};

}  // namespace visgrasp::robot

Q_DECLARE_METATYPE(visgrasp::robot::RobotState)
Q_DECLARE_METATYPE(visgrasp::robot::HelloAck)
Q_DECLARE_METATYPE(visgrasp::robot::LinkStats)
Q_DECLARE_METATYPE(visgrasp::robot::LinkState)
