// Parameters of the simulator (declared here, once; see config/params.h).
#include "config/param_tables.h"

namespace visgrasp {

std::vector<ParamDef> simParams() {
  return {
      choice("sim.camera", {"ideal", "rendered"}, 0,
             "Simulated camera: exact corner projection (the thesis's simulations) or a "
             "ray-cast image through the detector"),
      choice("sim.depth", {"width", "true", "points"}, 0,
             "Depth given to the law: from the pattern width, both points at one depth (3.2), "
             "the true per-point depths (the thesis's simulation 2), or per point from the "
             "silhouette widths (the detector's four corners)"),
      real("sim.frame_rate", "1/s", 0.0, 0.0, 1000.0,
           "Camera frame rate, one tick per frame (0: the scenario's scenario.frame_rate)"),
      real("sim.ideal_noise_px", "px", 0.0, 0.0, 20.0, "Ideal camera: Gaussian pixel noise"),
      real("sim.ideal_dropout", "", 0.0, 0.0, 1.0,
           "Ideal camera: probability that a frame's features are missing"),
      real("sim.ideal_near_range", "m", 0.45, 0.05, 10.0,
           "Ideal camera: near features are reported only this close to the target's axis "
           "(the detector's near range)", "cm", 100),
      real("sim.gripper_reach", "m", 0.10, 0.0, 1.0,
           "Jaw centre, horizontally ahead of the camera centre", "cm", 100),
      real("sim.gripper_drop", "m", 0.0, -0.5, 0.5, "Jaw centre below the camera centre", "cm",
           100),
      real("sim.capture_radius", "m", 0.02, 0.001, 0.2,
           "The can is caught when its axis is this close to the jaw centre", "cm", 100),
      // The true world against the model (robot.*, camera.*, the target spec): the controller,
      // its depth estimate, prediction and feedforward use the model; the simulated robot,
      // camera and can are these.
      real("world.focal_error", "", 0.0, -0.5, 1.0,
           "True world: relative error of the model's focal lengths (true lx, ly = model x (1 + e))"),
      real("world.principal_dx", "px", 0.0, -200, 200,
           "True world: principal point column, less the model's"),
      real("world.principal_dy", "px", 0.0, -200, 200,
           "True world: principal point row, less the model's"),
      real("world.k1", "", 0.0, -1, 1,
           "True world: radial distortion k1 the model does not know (added to camera.k1)"),
      real("world.k2", "", 0.0, -5, 5,
           "True world: radial distortion k2 the model does not know (added to camera.k2)"),
      angle("world.mount_pitch", 0.0, -20, 20,
            "True world: camera mounting pitch about its X axis (positive looks up)"),
      angle("world.mount_yaw", 0.0, -20, 20,
            "True world: camera mounting yaw about its Y axis, added to robot.theta_x"),
      real("world.L1_error", "", 0.0, -0.5, 0.5, "True world: relative error of robot.L1"),
      real("world.L2_error", "", 0.0, -0.5, 0.5, "True world: relative error of robot.L2"),
      real("world.L3_error", "", 0.0, -0.5, 0.5, "True world: relative error of robot.L3"),
      real("world.wheel_radius_error", "", 0.0, -0.5, 0.5,
           "True world: relative error of robot.wheel_radius"),
      real("world.wheel_base_error", "", 0.0, -0.5, 0.5,
           "True world: relative error of robot.wheel_base (the track)"),
      real("world.encoder_error", "", 0.0, -0.5, 0.5,
           "True world: relative error of both encoders' counts per revolution (robot.*_cpr)"),
      real("world.target_diameter_error", "", 0.0, -0.5, 0.5,
           "True world: relative error of the can's diameter against its spec (a depth scale)"),
      real("world.latency", "s", 0.0, 0.0, 2.0,
           "True world: time from a frame's capture to its command reaching the motors", "ms",
           1000),
      real("world.frame_drop", "", 0.0, 0.0, 0.9,
           "True world: probability that a frame is lost (no tick: the robot keeps the last "
           "command)"),
  };
}

}  // namespace visgrasp
