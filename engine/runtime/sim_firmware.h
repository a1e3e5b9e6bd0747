#pragma once
// The simulator's robot as firmware: the scenario's World as the board of the firmware core
// (RobotEndpoint), stepped with the robot clock, driven by the core's motor and gripper outputs
// and reporting its encoders, joints, gripper and faults back in every State (docs/protocol.md,
// docs/firmware.md). The core saturates commands by the robot's speed limits. Behind `visgrasp-cli
// robot-sim` and the engine's tests over ptys.
#include <QObject>
#include <QTimer>
#include <optional>

#include "robot/robot_endpoint.h"
#include "sim/world.h"

namespace visgrasp {

class SimFirmware : public QObject {
  Q_OBJECT
 public:
  SimFirmware(const WorldConfig& world, const robot::EndpointSettings& settings,
              QObject* parent = nullptr);

  // Starts the physics (5 ms steps, in step with the endpoint's clock, which is the time_us of
  // every State: the world's time is the robot's time).
  void start();
  // Stops sending after this much robot time (0: never), the "goes silent" fault.
  void setSilentAfter(double seconds) { silent_after_ = seconds; }
  // Fault bits of the robot's hardware (robot::kFaultEstop...), in every State until cleared;
  // kFaultEstop is the E-stop input: the core holds the motors at zero while it is set, whatever
  // is commanded, and they stay stopped after it until the next command (the robot's button).
  void setHardwareFaults(std::uint16_t faults);
  // A Hello from a new host (its nonce differs from the previous session's, or the first Hello)
  // puts the world back at the scenario's start and restarts the robot clock at 0, as a robot
  // switched on again; a Hello with the same nonce (the host re-handshaking) keeps both. With
  // keep = true the world and the clock always carry over.
  void setKeepWorld(bool keep) { keep_world_ = keep; }

  robot::RobotEndpoint& endpoint() { return endpoint_; }
  const World& world() const { return world_; }
  // The last velocity the motors were driven with (zero after a stop, the watchdog, an E-stop).
  const Command& applied() const { return applied_; }

 private:
  void step();
  void onHello(const robot::Hello& hello);

  robot::RobotEndpoint endpoint_;
  World world_;
  QTimer physics_;
  Command applied_ = Command::Zero();
  double silent_after_ = 0;
  std::uint16_t hardware_faults_ = 0;
  bool keep_world_ = false;
  std::optional<std::uint32_t> session_nonce_;  // of the last Hello
};

}  // namespace visgrasp
