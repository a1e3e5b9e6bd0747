// Parameters of engine/vision (declared here, once; see config/params.h). Pixel values are at the
// processing resolution (640x480 in full mode, 160x120 in thesis mode).
#include "config/param_tables.h"

namespace visgrasp {

std::vector<ParamDef> visionParams() {
  return {
      choice("vision.mode", {"full", "thesis"}, 0,
             "Detector resolution: full (as given, 640x480) or thesis (downsampled to 160x120)"),
      integer("vision.thesis_width", "px", 160, 32, 1280, "Processing width in thesis mode"),
      choice("vision.threshold", {"adaptive", "global"}, 0,
             "Binarisation: adaptive (local tile min/max) or global (one Otsu threshold)"),
      integer("vision.tile_size", "px", 8, 2, 64,
              "Adaptive threshold tile size (input pixels; scaled down in thesis mode)"),
      real("vision.black_ratio", "", 0.5, 0.05, 1.0,
           "Adaptive threshold: a neighbourhood holds black and white when min <= ratio x max"),
      integer("vision.min_contrast", "grey", 24, 1, 255,
              "Least max-min grey range of a tile neighbourhood to set its own threshold"),
      integer("vision.scan_step", "px", 2, 1, 16, "Column step of the vertical code scans"),
      real("vision.code_tolerance", "", 0.2, 0.01, 1.0,
           "Far code (3.3.1): allowed relative error of the ratio (V1+V2)/(V3+V4)"),
      real("vision.v15_tolerance", "", 0.4, 0.01, 2.0,
           "Far code: allowed relative difference between V1 and V5"),
      integer("vision.ssd_max", "px", 8, 0, 25,
              "Corner SSD (3.1) on the 0/1 image: most mismatching pixels of 25 for a corner"),
      integer("vision.near_ssd_max", "px", 12, 0, 25,
              "Near corners: most mismatching pixels of 25 (the bar's edges curve up close)"),
      integer("vision.ssd_search", "px", 2, 0, 8, "Corner SSD search radius around a scanned edge"),
      real("vision.side_step", "", 0.3, 0.05, 0.95,
           "Straight-side check: a band ends where the grey leaves its level by this fraction of "
           "the pattern's black-white contrast"),
      real("vision.near_end_black", "", 0.5, 0.05, 1.0,
           "Near: the bar's end columns must be black within this fraction of the way from the "
           "bar's middle black to the threshold"),
      real("vision.aspect_tolerance", "", 0.3, 0.01, 2.0,
           "Far pair choice (3.3.1): allowed relative error of width/height"),
      real("vision.near_aspect_tolerance", "", 0.3, 0.01, 2.0,
           "Near pair choice (3.3.2): allowed relative error of the V3 box's width/height"),
      real("vision.far_max_distance", "m", 2.5, 0.2, 20.0,
           "Far features are searched up to this camera-to-can distance (wider patterns only)"),
      real("vision.near_max_distance", "m", 0.6, 0.1, 5.0,
           "Near features are searched up to this camera-to-can distance (wider bars only)"),
      real("vision.near_code_tolerance", "", 0.05, 0.0, 0.5,
           "Near check (3.3.2): stripe edges of two row codes agree within this x bar width"),
      real("vision.stripe_count_tolerance", "", 0.12, 0.01, 0.5,
           "Near ID: allowed relative error of the measured stripe count"),
      integer("vision.min_far_height", "px", 12, 5, 4096, "Smallest pattern height searched"),
      integer("vision.min_near_height", "px", 8, 5, 4096, "Smallest V3 bar height searched"),
      integer("vision.min_columns", "", 3, 1, 64, "Scanned columns a pattern must span"),
      boolean("vision.second_look", true,
              "Far: when nothing is found, look again with each tile's threshold from its own "
              "column first (a can lit from one side)"),
      boolean("vision.subpixel", true, "Sub-pixel corner refinement"),
      choice("vision.depth_model", {"cylinder", "thesis"}, 0,
             "Depth from width: exact cylinder silhouettes, or the thesis's x' = x d / d' (3.2)"),
      integer("vision.target_id", "", -1, -1, 1000, "Target ID to servo to (-1: any ID)"),
  };
}

}  // namespace visgrasp
