#pragma once
// Robot end of protocol v2 (docs/protocol.md section 3) for tests and the robot simulator:
// answers Hello, hands commands on as signals, streams State, runs the robot-side command
// watchdog, refuses other protocol versions with Error(UnsupportedVersion), and injects faults
// (seeded) on demand. Transport: a QSerialPort or a raw fd
// (e.g. a pty master). Lives in one thread like any QObject; call it from that thread.
#include <QElapsedTimer>
#include <QObject>
#include <QSerialPort>
#include <QSocketNotifier>
#include <QTimer>
#include <memory>
#include <random>

#include "robot/protocol.h"

namespace visgrasp::robot {

// Faults applied by the endpoint, each drawn per frame from one seeded generator.
struct FaultInjection {
  double tx_drop = 0;     // share of outgoing frames not sent
  double tx_corrupt = 0;  // share of outgoing frames with one bit flipped
  double tx_delay = 0;    // share of outgoing frames sent delay_ms late (so out of order)
  int delay_ms = 50;
  double rx_drop = 0;     // share of incoming valid frames ignored
  double rx_corrupt = 0;  // share of incoming frames with one bit flipped before decoding
  std::uint64_t seed = 1;
  bool silent = false;       // send nothing at all (commands are still applied)
  double close_after_s = 0;  // > 0: close the transport this long after it was opened
};

struct EndpointSettings {
  std::uint8_t capabilities = kCapArm | kCapGripper;
  std::uint8_t range_sensors = 2;
  std::uint16_t default_command_timeout_ms = 250;
  std::uint16_t default_state_period_ms = 20;
  std::string firmware = "visgrasp-endpoint";  // at most 16 bytes (HelloAck)
  std::uint32_t robot_id = 0;                  // serial number in HelloAck, 0 = none
  FaultInjection faults;
};

enum class StopReason { StopCommand, Watchdog, InvalidCommand, NewSession, Closed };

struct EndpointStats {
  DecoderStats rx;
  std::uint64_t frames_sent = 0, dropped = 0, corrupted = 0, delayed = 0, rx_dropped = 0;
  std::uint64_t rx_corrupted = 0;  // incoming frames damaged by rx_corrupt
  std::uint64_t watchdog_stops = 0;
};

class RobotEndpoint : public QObject {
  Q_OBJECT

 public:
  explicit RobotEndpoint(EndpointSettings settings = {}, QObject* parent = nullptr);
  ~RobotEndpoint() override;

  // Opens a serial port (8N1). False with *error set if it cannot be opened.
  bool openSerial(const QString& port, qint32 baud, QString* error = nullptr);
  // Uses an open fd (made non-blocking); with take_ownership the endpoint closes it on close().
  bool attachFd(int fd, bool take_ownership);
  // Opens a new pseudo-terminal and serves its master side; *slave_path is the device a host
  // opens (set raw). False with *error set if the system has no pty to give.
  bool openPty(QString* slave_path, QString* error = nullptr);
  void close();
  bool isOpen() const;

  void setFaults(const FaultInjection& f);
  void setSilent(bool silent) { settings_.faults.silent = silent; }
  // The measured part of the state (encoders, joints, gripper, ranges, hardware fault bits);
  // the endpoint adds time_us, last_command_seq and its own fault bits.
  void setMeasuredState(const RobotState& s) { measured_ = s; }

  bool sessionOpen() const { return session_; }
  std::uint16_t commandTimeoutMs() const { return command_timeout_ms_; }
  std::uint16_t statePeriodMs() const { return state_period_ms_; }
  const EndpointStats& stats() const;
  std::uint32_t lastCommandSeq() const { return last_command_seq_; }
  // The robot clock (s since the endpoint was made or restarted), the time_us of every State.
  double uptime() const { return double(clock_.nsecsElapsed()) * 1e-9; }
  // As a robot switched on again: the clock restarts at 0 and no command was applied yet
  // (last_command_seq 0). The session, if any, stays open.
  void restartClock() {
    clock_.start();
    last_command_seq_ = 0;
  }

 signals:
  void sessionOpened(const visgrasp::robot::Hello& requested);
  void velocityApplied(const visgrasp::robot::VelocityCommand& u);
  void motorsStopped(visgrasp::robot::StopReason reason, std::uint32_t last_command_seq);
  void gripperCommanded(visgrasp::robot::GripperAction action, std::uint32_t seq);
  void transportClosed();
  // The host closed its side of the pty (read after every byte it wrote before).
  void hostHungUp();

 private:
  void onBytes(std::span<const std::uint8_t> data);
  void handleFrame(const Frame& f);
  void send(const Message& m);
  void writeBytes(const std::uint8_t* data, std::size_t n);
  void flushFd();
  void readFd();
  void sendState();
  void onWatchdog();
  void stopMotors(StopReason reason);
  // Stops, sets INVALID_COMMAND and answers Error(InvalidCommand, text).
  void rejectCommand(std::string_view text);
  void sendError(ErrorCode code, std::string_view text);
  void armWatchdog() { watchdog_.start(command_timeout_ms_); }
  bool draw(double share);

  EndpointSettings settings_;
  QSerialPort port_{this};
  int fd_ = -1;
  bool own_fd_ = false;
  std::unique_ptr<QSocketNotifier> read_notifier_, write_notifier_;
  QByteArray fd_pending_;               // bytes the fd did not take yet
  std::vector<std::uint8_t> rx_frame_;  // with rx_corrupt: the incoming frame so far
  QTimer state_timer_{this};
  QTimer watchdog_{this};
  QTimer close_timer_{this};
  QTimer fd_retry_timer_{this};  // re-enables reading after EIO (no peer on the pty)
  QElapsedTimer clock_;
  Decoder decoder_;
  std::mt19937_64 rng_;
  RobotState measured_;
  bool session_ = false;
  bool host_present_ = false;  // bytes came from the pty's slave side since it last hung up
  bool moving_ = false;
  bool timeout_fault_ = false, invalid_fault_ = false;
  std::uint16_t command_timeout_ms_ = 250, state_period_ms_ = 20;
  std::uint32_t last_command_seq_ = 0;
  std::uint16_t tx_seq_ = 0;
  mutable EndpointStats stats_;
};

}  // namespace visgrasp::robot

Q_DECLARE_METATYPE(visgrasp::robot::VelocityCommand)
Q_DECLARE_METATYPE(visgrasp::robot::Hello)
Q_DECLARE_METATYPE(visgrasp::robot::StopReason)
Q_DECLARE_METATYPE(visgrasp::robot::GripperAction)
