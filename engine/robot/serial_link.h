#pragma once
// Host end of the robot serial link (protocol v2, docs/protocol.md): owns the port, handshakes,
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
#include "config/types.h"
#include "robot/protocol.h"

namespace visgrasp::robot {

// What a plausible State can say (docs/protocol.md, "What the host checks"): a State outside
// these is refused, counted and reported, and never believed.
struct StateLimits {
  double theta1_min = -0.6236, theta1_max = 0.6236;  // rad, the joint's range plus a margin
  double theta2_min = -1.6708, theta2_max = 1.6708;  // rad
  double wheel_counts_per_s = 1e9;  // largest plausible encoder rate (2x the base's top speed)
  static StateLimits fromParams(const ParamSet& p);
};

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
  int heartbeat_period_ms = 50;        // heartbeat when nothing was sent for this long
  int robot_command_timeout_ms = 250;  // asked for in Hello; idle-stop delay on the host side
  int state_period_ms = 20;            // asked for in Hello
  StateLimits limits;
  static LinkSettings fromParams(const ParamSet& p, const QString& port);
};

// Refused: the robot that answered cannot be driven (another robot than before, a state period
// the watchdog cannot watch); nothing is sent but Stop until open() is called again.
enum class LinkState { Closed, Opening, Handshaking, Streaming, Lost, Reconnecting, Refused };

struct LinkStats {
  quint64 frames_sent = 0, bytes_sent = 0;
  quint64 frames_received = 0, bytes_received = 0;
  quint64 crc_errors = 0, malformed = 0, oversize = 0, unknown = 0;  // unknown: type or version
  quint64 resyncs = 0;          // bad frames skipped (sum of the four above)
  quint64 dropped = 0;          // queued velocity/heartbeat frames dropped before sending
  quint64 rx_seq_gaps = 0;      // robot frames missing according to their seq counter
  quint64 rx_out_of_order = 0;  // robot frames older than the newest seen (late states ignored)
  quint64 reconnects = 0;       // successful re-opens of the port after a loss
  quint64 refused_states = 0;   // States refused as implausible (never believed)
  quint64 refused_acks = 0;     // HelloAcks not answering our Hello (another nonce)
  quint64 held_commands = 0;    // velocities not sent: no fresh State of this session
  quint64 tx_gap_max_us = 0;    // longest time between two frames sent while streaming
  bool operator==(const LinkStats&) const = default;
};

// What a wrapper (the engine's serial Robot) needs each tick; safe to read from any thread.
struct LinkSnapshot {
  LinkState state = LinkState::Closed;
  std::optional<HelloAck> hello;       // capabilities of the robot, once handshaken
  std::optional<RobotState> robot;     // last plausible state of this session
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
  // Queued only while Streaming and a plausible State of this session younger than the link
  // watchdog has arrived; otherwise (and for a non-finite u) the link sends Stop instead.
  // Returns whether it was queued.
  bool sendVelocity(const Command& u, std::uint32_t seq);
  bool sendGripper(GripperAction action, std::uint32_t seq);
  // Never dropped: jumps the queue and removes queued velocity commands. False if no port.
  bool sendStop(std::uint32_t seq);

  LinkState state() const { return state_; }
  const LinkSettings& settings() const { return settings_; }
  LinkStats stats() const;
  LinkSnapshot snapshot() const;  // thread-safe
  // Times between consecutive frames sent while streaming, in 1 ms bins (the last bin holds
  // everything from kGapBins - 1 ms on). Thread-safe.
  static constexpr int kGapBins = 1000;
  std::vector<quint64> txGapHistogram() const;
  // Steady clock (ns) used by snapshot().robot_state_received_ns.
  static qint64 nowNs();
  // Why a State is implausible (the field and its value), or empty when it is plausible.
  // `previous`: the last plausible State of the same session (nullptr: the first), received
  // `host_dt` s before this one; `ranges`: the range count HelloAck announced.
  static QString implausible(const RobotState& s, const RobotState* previous, double host_dt,
                             const StateLimits& limits, int ranges);
  // A port error in the operator's words ("the device went away"), not the driver's.
  static QString portErrorText(QSerialPort::SerialPortError error);

 signals:
  void linkStateChanged(visgrasp::robot::LinkState state, const QString& name);
  void stateReceived(const visgrasp::robot::RobotState& state);
  // A session opened (HelloAck to our Hello); `first`: the first of this open(). A later one
  // means the robot or the link restarted: its counters and clock begin anew.
  void helloReceived(const visgrasp::robot::HelloAck& capabilities, bool first);
  // A State refused as implausible: what was wrong, naming the field and its value.
  void stateRefused(const QString& reason);
  // The session was refused (state Refused): why, in the operator's words.
  void sessionRefused(const QString& reason);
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
  void onIdleTimer();
  void refuse(const QString& reason);
  void acceptHello(const HelloAck& ack);
  void acceptState(const RobotState& st);
  void noteTx();  // a frame went out: the gap statistics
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
  QTimer watchdog_{this};         // single shot, restarted by every plausible State
  QTimer heartbeat_timer_{this};  // single shot, restarted by every frame sent
  QTimer idle_timer_{this};       // single shot, restarted by every velocity: host-side idle stop
  QTimer stats_timer_{this};      // coalesces statsChanged
  Decoder decoder_;
  std::deque<Message> queue_;
  std::uint16_t tx_seq_ = 0;
  std::optional<std::uint16_t> last_rx_seq_;
  bool idle_stop_sent_ = true;
  std::uint32_t nonce_ = 0;  // this open()'s session nonce, sent in every Hello
  std::optional<std::pair<std::string, std::uint32_t>> identity_;  // firmware, robot id
  bool foreign_reported_ = false;
  int ranges_ = 0;                        // range readings per State, as HelloAck said
  std::optional<RobotState> last_state_;  // last plausible State of this session
  qint64 last_state_ns_ = 0;
  qint64 last_tx_ns_ = 0;               // while streaming (0: no frame sent yet)
  std::vector<quint64> gap_histogram_;  // guarded by snapshot_mutex_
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
