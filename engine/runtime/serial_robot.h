#pragma once
// The robot behind a serial port (docs/protocol.md), as the engine's Robot: the engine cannot
// tell it from the in-process simulated robot. Lives in the engine thread with its SerialLink.
#include <memory>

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
  ~SerialRobot() override;

  bool start(QString* error) override;
  void send(const Command& u, bool close_gripper, quint32 seq) override;
  void stop() override;
  RobotFeedback feedback() const override;
  QString describe() const override;
  robot::LinkStats linkStats() const override { return link_.stats(); }
  // Where the robot stands when the run starts, in {W} (default: the origin). The odometry in
  // feedback() starts there, as the simulated robot's does. Call before start().
  void setStartPose(const BasePose& start) { feedback_.odometry = start; }
  // Robot clock of the last state (s, unwrapped), for a scenario's target motion in step with
  // the simulated robot (robot-sim's world time is its clock).
  double robotTime() const;
  robot::SerialLink& link() { return link_; }

 private:
  void onState(const robot::RobotState& s);

  QString port_;
  ParamSet params_;
  RobotModel model_;
  robot::SerialLink link_;
  RobotFeedback feedback_;
  bool have_state_ = false;
  std::int32_t last_ticks_[2] = {0, 0};
  bool gripper_closed_ = false;
  quint32 seq_ = 0;
  double robot_time_ = 0.0;
  std::uint32_t last_time_us_ = 0;
};

}  // namespace visgrasp
