// Parameters of the robot serial link (engine/robot; declared here, once; see config/params.h).
#include "config/param_tables.h"

namespace visgrasp {

std::vector<ParamDef> linkParams() {
  return {
      integer("link.baud", "baud", 115200, 1200, 4000000,
              "Serial line speed; 8 data bits, robot protocol v2 (docs/protocol.md)"),
      choice("link.parity", {"none", "even", "odd"}, 0, "Serial parity"),
      choice("link.stop_bits", {"one", "two"}, 0, "Serial stop bits"),
      choice("link.flow_control", {"none", "hardware", "software"}, 0,
             "Serial flow control (RTS/CTS or XON/XOFF)"),
      real("link.watchdog_timeout", "s", 0.5, 0.05, 10.0,
           "No robot state for this long means the link is lost (even if the port is open)", "ms",
           1000),
      real("link.reconnect_interval", "s", 0.5, 0.05, 10.0,
           "Retry period for re-opening a lost port and for repeating Hello", "ms", 1000),
      integer("link.queue_length", "frames", 8, 1, 256,
              "Write queue bound; the oldest velocity commands are dropped first when full"),
      real("link.heartbeat_period", "s", 0.05, 0.01, 1.0,
           "Send a heartbeat when nothing else was sent for this long", "ms", 1000),
      real("link.robot_command_timeout", "s", 0.25, 0.05, 2.0,
           "Robot-side watchdog asked for in Hello: no command for this long stops the motors; "
           "the host sends Stop itself when no velocity came for this long",
           "ms", 1000),
      real("link.state_period", "s", 0.02, 0.005, 1.0,
           "Robot state period asked for in Hello; a robot that answers with more than a third "
           "of link.watchdog_timeout is refused",
           "ms", 1000),
      angle("link.joint_margin", 5.0, 0.0, 60.0,
            "A State whose joint angle lies further than this outside the joint's range is "
            "refused as implausible"),
  };
}

}  // namespace visgrasp
