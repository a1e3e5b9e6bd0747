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
  };
}

}  // namespace visgrasp
