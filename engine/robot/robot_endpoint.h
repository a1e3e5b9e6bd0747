#pragma once
// Robot end of protocol v2 (docs/protocol.md section 3) for tests and the robot simulator: the
// robot firmware's C core (firmware/src/vg_robot.h: session, State, watchdog, fault bits,
// saturation, gripper, E-stop) behind a Qt transport, as its board. The board's hardware is the
// measured state (setMeasuredState) and the signals below; what the core does is told as signals
// too. Outside the core, and only here: the fault injection (seeded) and the transport, a
// QSerialPort or a raw fd (e.g. a pty master). Lives in one thread like any QObject; call it from
// that thread.
#include <QElapsedTimer>
#include <QObject>
#include <QSerialPort>
#include <QSocketNotifier>
#include <QTimer>
#include <memory>
#include <random>

#include "robot/protocol.h"
#include "vg_robot.h"

namespace visgrasp::robot {

// Faults applied by the endpoint, each drawn per frame from one seeded generator.
struct FaultInjection {
  double tx_drop = 0;     // share of outgoing frames not sent
  double tx_corrupt = 0;  // share of outgoing frames with one bit flipped
  double tx_delay = 0;    // share of outgoing frames sent delay_ms late (so out of order)
  int delay_ms = 50;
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
  std::string firmware = "visgrasp-endpoint";       // at most 16 bytes (HelloAck)
  std::uint32_t robot_id = 0;                       // serial number in HelloAck, 0 = none
  float wheel_radius = 0.075f, wheel_base = 0.40f;  // m: (v_B, w_B) to the wheels' rad/s
  // Saturation by the worst ratio: |v_B| m/s, |w_B|, |dtheta1|, |dtheta2| rad/s; 0 = no limit.
  std::array<float, 4> limits{};
  std::uint16_t gripper_timeout_ms = 0;  // GRIPPER fault when not there in time; 0 = never
  FaultInjection faults;
};

enum class StopReason { StopCommand, Watchdog, InvalidCommand, NewSession, Closed };

struct EndpointStats {
  DecoderStats rx;
  std::uint64_t frames_sent = 0, dropped = 0, corrupted = 0, delayed = 0;
  std::uint64_t rx_corrupted = 0;  // incoming frames damaged by rx_corrupt
  std::uint64_t watchdog_stops = 0;
};

class RobotEndpoint : public QObject {
  Q_OBJECT

 public:
  explicit RobotEndpoint(EndpointSettings settings = {}, QObject* parent = nullptr);
  ~RobotEndpoint() override;
  RobotEndpoint(const RobotEndpoint&) = delete;
  RobotEndpoint& operator=(const RobotEndpoint&) = delete;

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
  // What the board's sensors read: encoders, joints, the gripper (Open, Closed, Moving, Holding
  // as sensed; Unknown: no sensor), ranges, hardware fault bits (kFaultEstop: the E-stop input,
  // which holds the motors at zero). The core adds time_us, last_command_seq, its own fault bits
  // and the gripper's state as its state machine sees it.
  void setMeasuredState(const RobotState& s);

  bool sessionOpen() const { return core_.session != 0; }
  std::uint16_t commandTimeoutMs() const { return core_.timeout_ms; }
  std::uint16_t statePeriodMs() const { return core_.period_ms; }
  const EndpointStats& stats() const;
  std::uint32_t lastCommandSeq() const { return core_.last_command_seq; }
  // The robot clock (s since the endpoint was made or restarted, in ms steps), the time_us of
  // every State.
  double uptime() const { return double(vg_robot_uptime_ms(&core_)) * 1e-3; }
  // As a robot switched on again: the clock restarts at 0, no command was applied yet
  // (last_command_seq 0), the gripper was never commanded. The session, if any, stays open.
  void restartClock() { vg_robot_restart(&core_); }

 signals:
  void sessionOpened(const visgrasp::robot::Hello& requested);
  void velocityApplied(const visgrasp::robot::VelocityCommand& u);
  void motorsStopped(visgrasp::robot::StopReason reason, std::uint32_t last_command_seq);
  void gripperCommanded(visgrasp::robot::GripperAction action, std::uint32_t seq);
  // What the core drives the hardware with: wheel speeds and joint rates (rad/s), each time they
  // change (zero after any stop and while the E-stop is pressed), and the gripper (on a change).
  void motorsDriven(float wheel_left, float wheel_right, float dtheta1, float dtheta2);
  void gripperDriven(bool close);
  void transportClosed();
  // The host closed its side of the pty (read after every byte it wrote before).
  void hostHungUp();

 private:
  friend struct EndpointBoard;  // the core's board functions
  void onBytes(std::span<const std::uint8_t> data);
  // Runs the core on what has arrived and schedules its next timed work.
  void poll();
  void onEvent(const vg_event& e);
  void sendFrame(const std::uint8_t* data, std::size_t n);  // the core's uart_write
  void writeBytes(const std::uint8_t* data, std::size_t n);
  void flushFd();
  void readFd();
  bool draw(double share);

  EndpointSettings settings_;
  vg_config config_{};
  vg_board board_{};
  vg_robot core_{};
  QSerialPort port_{this};
  int fd_ = -1;
  bool own_fd_ = false;
  std::unique_ptr<QSocketNotifier> read_notifier_, write_notifier_;
  QByteArray fd_pending_;               // bytes the fd did not take yet
  std::vector<std::uint8_t> rx_frame_;  // with rx_corrupt: the incoming frame so far
  std::vector<std::uint8_t> rx_;        // received, not yet taken by the core
  std::size_t rx_taken_ = 0;
  QTimer tick_{this};  // the core's next timed work
  QTimer close_timer_{this};
  QTimer fd_retry_timer_{this};  // re-enables reading after EIO (no peer on the pty)
  QElapsedTimer clock_;          // the board's millisecond clock
  std::mt19937_64 rng_;
  RobotState measured_;
  float wheels_[2] = {0, 0};   // set_wheels, told with set_joints (the core calls both)
  bool host_present_ = false;  // bytes came from the pty's slave side since it last hung up
  bool polling_ = false;
  mutable EndpointStats stats_;
};

}  // namespace visgrasp::robot

Q_DECLARE_METATYPE(visgrasp::robot::VelocityCommand)
Q_DECLARE_METATYPE(visgrasp::robot::Hello)
Q_DECLARE_METATYPE(visgrasp::robot::StopReason)
Q_DECLARE_METATYPE(visgrasp::robot::GripperAction)
