// Parameters of the simulated camera's rendered mode (engine/sim/render.h; declared here, once).
#include "config/param_tables.h"

namespace visgrasp {

std::vector<ParamDef> renderParams() {
  return {
      real("render.gain", "grey/radiance", 230, 0, 2000,
           "Grey levels per unit radiance (white, fully lit: about offset + gain)"),
      real("render.offset", "grey", 10, 0, 255, "Black level: grey of radiance 0"),
      real("render.noise_sigma", "grey", 2.0, 0, 50, "Gaussian sensor noise, standard deviation"),
      integer("render.motion_blur_samples", "", 1, 1, 64,
              "Sub-frames averaged over the exposure (1: no motion blur)"),
      real("render.exposure_fraction", "", 1.0 / 3, 0, 1,
           "Shutter open time / frame interval: motion blur spans the camera motion over the "
           "last this much of the interval (1/3: 11 ms at 30 fps)"),
      integer("render.aa", "", 4, 1, 16,
              "Edge pixels get aa x aa samples (n-rooks: edges located to 1/aa^2 px)"),
      real("render.floor_albedo", "", 0.35, 0, 1, "Floor reflectance (mean)"),
      real("render.floor_contrast", "", 0.3, 0, 1, "Floor checker contrast (albedo x (1 +- c))"),
      real("render.floor_tile", "m", 0.3, 0.01, 10, "Floor checker square size", "cm", 100),
      text("render.floor_texture",
           "A photograph (image file) for the floor instead of the checker, tiled; empty: the "
           "checker"),
      real("render.floor_texture_width", "m", 2.0, 0.01, 100,
           "Floor width the photo's width covers (its texels are square)", "cm", 100),
      boolean("render.wall", true, "Draw a wall behind the target"),
      real("render.wall_distance", "m", 1.5, 0.05, 100,
           "Wall distance behind the target's axis, seen from the robot's start", "cm", 100),
      real("render.wall_albedo", "", 0.6, 0, 1, "Wall reflectance (mean)"),
      real("render.wall_contrast", "", 0.15, 0, 1, "Wall checker contrast (albedo x (1 +- c))"),
      real("render.wall_tile", "m", 0.5, 0.01, 10, "Wall checker square size", "cm", 100),
      text("render.wall_texture",
           "A photograph (image file) for the wall instead of the checker, tiled; empty: the "
           "checker"),
      real("render.wall_texture_width", "m", 2.0, 0.01, 100,
           "Wall width the photo's width covers (its texels are square)", "cm", 100),
      real("render.table_half_size", "m", 0.3, 0.05, 5,
           "Half the side of the square table top (when the support is above the floor)", "cm",
           100),
      real("render.table_thickness", "m", 0.03, 0.005, 0.5, "Table top thickness", "cm", 100),
      real("render.table_albedo", "", 0.45, 0, 1, "Table reflectance"),
      real("render.cap_albedo", "", 0.7, 0, 1, "Reflectance of the can's top lid"),
      real("render.background_albedo", "", 0.8, 0, 1,
           "Radiance of rays that hit nothing (no wall: open space)"),
      real("render.light_ambient", "", 0.55, 0, 2, "Ambient light (radiance of albedo 1, unlit)"),
      real("render.light_diffuse", "", 0.45, 0, 2, "Directional light strength (Lambert)"),
      angle("render.light_azimuth", 30, -180, 180,
            "Direction to the light, about the vertical: 0 = behind the start pose (-z), + to +x"),
      angle("render.light_elevation", 45, 0, 90, "Direction to the light, above the horizon"),
      real("render.gloss_metal", "", 0.0, 0, 20,
           "Highlight on the can's aluminium above and below the print (Blinn-Phong): peak "
           "radiance per unit of light_diffuse (0: matte)"),
      integer("render.shininess_metal", "", 40, 1, 255,
              "Blinn-Phong exponent of the aluminium (larger: a narrower highlight)"),
      real("render.gloss_print", "", 0.0, 0, 20,
           "Highlight on the printed sheet (a glossy print or laminate), as gloss_metal"),
      integer("render.shininess_print", "", 10, 1, 255, "Blinn-Phong exponent of the print"),
  };
}

}  // namespace visgrasp
