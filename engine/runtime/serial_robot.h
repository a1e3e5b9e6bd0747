#pragma once
// The robot behind a serial port (docs/protocol.md), as the engine's Robot: the engine cannot
// tell it from the in-process simulated robot. Lives in the engine thread; its SerialLink runs
// in a thread of its own, so the line's heartbeat and watchdogs keep their timing whatever a
// tick (render, detect) costs.
#include <QThread>

#include "config/params.h"
#include "robot/serial_link.h"
#include "runtime/robot.h"

namespace visgrasp {

class SerialRobot : public Robot {
  Q_OBJECT
 public:
  // `port`: a device path ("/dev/ttyUSB0", a pty or a symlink to one); link.* and robot.*
  // parameters (wheel geometry and encoder resolution for the odometry).
  SerialRobot(const QString& port, const ParamSet& params, QObject* parent = nullptr);
  // Stops the robot: the last frame on the line is a Stop, written before the port closes.
  ~SerialRobot() override;

  bool start(QString* error) override;
  void send(const Command& u, bool close_gripper, quint32 seq) override;
  void stop() override;
  RobotFeedback feedback() const override;
  QString describe() const override;
  QString blockingFault() const override;
  robot::LinkStats linkStats() const override { return link_->snapshot().stats; }
  std::vector<quint64> txGapHistogram() const { return link_->txGapHistogram(); }
  // Where the robot stands when the run starts, in {W} (default: the origin). The odometry in
  // feedback() starts there, as the simulated robot's does. Call before start().
  void setStartPose(const BasePose& start) { feedback_.odometry = start; }
  // Robot clock since the run's first State (s, unwrapped, continued across new sessions), for a
  // scenario's target motion in step with the simulated robot (robot-sim's world time is its
  // clock).
  double robotTime() const;

 private:
  void onState(const robot::RobotState& s);
  void onLinkState(robot::LinkState s, const QString& name);
  void onFaults(std::uint16_t faults);

  QString port_;
  ParamSet params_;
  RobotModel model_;
  QThread thread_;
  robot::SerialLink* link_;  // lives in thread_
  // Engine thread.
  RobotFeedback feedback_;
  bool have_state_ = false;  // a State of the current session arrived (the next are deltas)
  bool was_streaming_ = false;
  std::int32_t last_ticks_[2] = {0, 0};
  std::uint16_t faults_ = 0;
  bool gripper_closed_ = false;
  quint32 seq_ = 0;
  double robot_time_ = 0.0;
  bool have_time_ = false;
  std::uint32_t last_time_us_ = 0;
};

}  // namespace visgrasp
