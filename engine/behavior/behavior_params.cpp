// Parameters of the behaviours (declared here, once; see config/params.h).
#include "config/param_tables.h"

namespace visgrasp {

std::vector<ParamDef> behaviorParams() {
  return {
      integer("behavior.near_enter_frames", "frames", 3, 1, 100,
              "Approach near takes over after the near features are seen this many frames"),
      integer("behavior.near_exit_frames", "frames", 10, 1, 1000,
              "Approach far takes back over after the near features are missed this many frames"),
      real("behavior.lost_hold", "s", 0.5, 0.0, 10.0,
           "When the features are lost, keep servoing on predicted features this long"),
      boolean("behavior.search", false, "When the target is lost, turn in place to find it"),
      real("behavior.search_rate", "rad/s", 0.3, 0.01, 3.0, "Turn rate while searching", "deg/s",
           180 / std::numbers::pi),
      real("behavior.stale_frame_age", "s", 0.3, 0.01, 10.0,
           "Safety stops the robot when the newest frame is older than this"),
      real("behavior.avoid_distance", "m", 0.0, 0.0, 5.0,
           "Avoid: a range reading below this stops the robot (0 = off)", "cm", 100),
      choice("behavior.avoid_mode", {"stop", "turn"}, 0, "Avoid: stop, or turn away in place"),
      real("behavior.avoid_turn_rate", "rad/s", 0.4, 0.01, 3.0, "Avoid: turn rate", "deg/s",
           180 / std::numbers::pi),
      boolean("behavior.track_moving", true,
              "Feed the target's own image motion forward (tracks a moving target)"),
      real("behavior.track_filter", "s", 0.3, 0.0, 10.0,
           "Time constant of the target image-motion estimate"),
      integer("behavior.target_id", "", -1, -1, 1000, "Servo to this target ID only (-1: any)"),
      real("behavior.latency", "s", 0.0, 0.0, 2.0,
           "Known time from a frame's capture to its command reaching the motors: the approach "
           "servos from where the features will be by then, the grasp counts the forward drive "
           "still on its way", "ms", 1000),
      real("grasp.forward_distance", "m", 0.05, 0.0, 1.0,
           "Grasp: drive forward this far (odometry and the commands on their way) before "
           "closing", "cm", 100),
      real("grasp.forward_speed", "m/s", 0.05, 0.001, 1.0, "Grasp: forward speed"),
      real("grasp.close_timeout", "s", 4.0, 0.1, 60.0,
           "Grasp: the gripper must report closed within this time"),
  };
}

}  // namespace visgrasp
