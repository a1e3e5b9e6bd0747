#pragma once
// The band-pattern target detector of thesis chapter 3 (far and near features, ID, depth), at
// full resolution with adaptive binarisation and sub-pixel corners. Plain C++ and OpenCV, no
// clocks: the caller measures the time. Reuses its buffers (no allocation per frame after the
// first at a given image size).
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "config/models.h"
#include "config/params.h"
#include "vision/run_code.h"
#include "vision/target_spec.h"

namespace visgrasp::vision {

enum class Mode { Full, Thesis };            // 640x480 as given, or the thesis's 160x120
enum class Threshold { Adaptive, Global };   // tile min/max threshold, or one Otsu threshold
enum class DepthModel { Cylinder, Thesis };  // exact silhouette geometry, or x' = x d / d' (3.2)

// Lens distortion, OpenCV's model (camera.k1 k2 p1 p2 k3); all zero: a pinhole camera.
struct Lens {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  bool none() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
};

// Every threshold of the detector (declared in vision_params.cpp as "vision.*").
struct DetectorConfig {
  Mode mode = Mode::Full;
  int thesis_width = 160;  // processing width in thesis mode, px
  Threshold threshold = Threshold::Adaptive;
  int tile_size = 8;              // adaptive threshold tile, px (at the input resolution)
  int min_contrast = 24;          // grey levels; tiles with less take their neighbours' threshold
  double black_ratio = 0.5;       // a neighbourhood's min must be <= this x its max (real black)
  int scan_step = 2;              // column scan step, px
  CodeTolerance code;             // far ratio test (3.3.1)
  int ssd_max = 8;                // SSD (3.1) on 0/1 pixels: max mismatches of 25 for a corner
  int near_ssd_max = 12;          // the same for the V3 bar's corners (its edges curve more)
  int ssd_search = 2;             // corner search radius around a scanned edge, px
  double side_step = 0.3;         // straight sides: a band ends at this fraction of the contrast
  double near_end_black = 0.5;    // near: end columns within this of the way black -> threshold
  double aspect_tolerance = 0.3;  // far: |aspect / expected - 1| allowed (3.3.1 step 2)
  double near_aspect_tolerance = 0.3;    // near: the same for the V3 box (3.3.2 step 2)
  double far_max_distance = 2.5;         // far features searched up to this distance, m
  double near_max_distance = 0.6;        // near features searched up to this distance, m
  double near_code_tolerance = 0.05;     // near: stripe edges agree within this x bar width
  double stripe_count_tolerance = 0.12;  // near ID: |N_measured / N - 1| allowed
  int min_far_height = 12;  // smallest pattern height searched, px (processing resolution)
  int min_near_height = 8;  // smallest V3 height searched, px
  int min_columns = 3;      // scanned columns a pattern must span
  bool subpixel = true;     // sub-pixel refinement of the corners
  bool second_look = true;  // nothing found: the far pattern again, column thresholds first
  DepthModel depth_model = DepthModel::Cylinder;
  int target_id = -1;  // the ID to servo to; -1 accepts any ID of the family
  TargetFamily family = defaultTargetFamily();
  CameraModel camera;  // lx, cx for depth and the near ID; at the input resolution
  Lens lens;           // the camera's lens distortion (camera.k1 ...)
  // The camera's tilt against the can's (vertical) axis, for the cylinder depth model: pitch
  // (rad, positive looks up) and roll (rad, about the optical axis), from the arm's encoders
  // where known (0: level, the depth then uses horizontal angles only).
  double camera_pitch = 0, camera_roll = 0;

  // Reads the "vision.*" parameters and the camera model from a ParamSet.
  static DetectorConfig fromParams(const ParamSet& p);
};

// Four corners of a box on the cylinder (pixel coordinates of the input image, origin at the
// top-left pixel's centre) and their depths (camera z, m). tl, br, tr, bl are undistorted
// (pinhole) pixels, what the control law uses; raw_* are the same corners in the image as given
// (equal to them without lens distortion).
struct Features {
  bool found = false;
  cv::Point2d tl, br, tr, bl;
  cv::Point2d raw_tl, raw_br, raw_tr, raw_bl;
  bool has_tr = false, has_bl = false;
  int id = -1;                        // target ID
  double depth_tl = 0, depth_br = 0;  // per-point depth, m (top row, bottom row)
  double depth = 0;                   // one depth for both points (thesis 3.4), m
  double aspect_error = 0;            // relative aspect-ratio error of the chosen pair
  double confidence = 0;              // 0..1
};

// What the detector considered (for display).
struct Candidate {
  enum Kind { FarTopLeft, FarBottomRight, NearTopLeft, NearBottomRight };
  Kind kind;
  cv::Point2d p;
  int id;
};

enum class DetectStatus { Ok, BadInput };

// How far the best candidate got through the checks (for display and diagnosis): the stage that
// rejected it is the next one.
enum class Stage {
  NoHit,    // no column read the code
  Hits,     // columns read the code, but none formed a wide enough candidate
  Cluster,  // a candidate formed, but its code is too sparse, its sides not straight (far) or
            // its size cannot give the aspect ratio
  Sides,    // straight sides, but no corner passed the SSD template (3.1) and code check
  Corners,  // corners found, but the pair's aspect ratio or the refined box's shape (far) / the
            // row codes (near) failed
  Codes,    // near only: row codes agree, but the stripe count, margins, ends or aspect failed
  Aspect,   // aspect ratio within tolerance (found)
};

// One frame's result.
struct Detection {
  DetectStatus status = DetectStatus::Ok;
  std::string message;  // why BadInput
  bool found = false;   // far or near features found
  Features far, near;
  int id = -1;         // ID of the features found (far first)
  double depth_m = 0;  // depth of the features (far if found, else near), m
  double confidence = 0;
  std::vector<Candidate> candidates;
  Stage far_stage = Stage::NoHit, near_stage = Stage::NoHit;  // how far the checks got
};

// The detector with its reusable buffers.
class Detector {
 public:
  explicit Detector(DetectorConfig config = {});
  const DetectorConfig& config() const { return cfg_; }
  void setConfig(const DetectorConfig& config) { cfg_ = config; }
  // The camera's tilt for the next frames' depths (DetectorConfig::camera_pitch, camera_roll),
  // from the arm's encoders.
  void setCameraTilt(double pitch, double roll) {
    cfg_.camera_pitch = pitch;
    cfg_.camera_roll = roll;
  }

  // Detects the target in an 8-bit grey image (CV_8UC1, at least 16x16). Never throws on bad
  // input: returns status BadInput and a message.
  Detection detect(const cv::Mat& grey8);

  // The binarised image of the last frame (0/1, processing resolution), for display and tests.
  const cv::Mat& binary() const { return bin_; }

 private:
  // A column scan that read a band code: far (V1..V5 edges) or near (the V3 bar's two edges).
  struct ColumnHit {
    int x = 0;          // column, px
    int k = 0;          // column index (x / scan_step)
    int edges[6] = {};  // far: tops of V1..V5 and bottom of V5; near: top, bottom of V3
    int family_index = -1;
    double error = 0;
    bool cut_top = false, cut_bottom = false;  // runs off the image there (edge inferred)
    bool solid_mid = false;  // far: V3 read as one black run (between two stripes)
    int top() const { return edges[0]; }
  };

  // A box found on the cylinder: approximate corners, then refined.
  struct Box {
    double uL = 0, uR = 0;                          // approximate silhouettes
    double topL = 0, topR = 0, botL = 0, botR = 0;  // approximate top/bottom edge rows
    int xTL = 0, xTR = 0, xBL = 0, xBR = 0;         // columns where those rows were seen
    // The outermost hit columns' own top-left and bottom-right rows: a second start for the
    // edge tracking when the template's corner (topL, botR) is off the edge.
    int hxTL = -1, hxBR = -1;
    double htopL = 0, hbotR = 0;
    // A hit column near the middle and its top and bottom rows: the last start (near only).
    int hxMid = -1;
    double htopMid = 0, hbotMid = 0;
    std::vector<int> rowsL, rowsR;                  // rows where the silhouettes can be measured
    double width = 0;  // the width the target's aspect ratio gives the box's height, px
    // Rows from the top (bottom) edge where the same column shows the black and the white level.
    int top_black = 1, top_white = -2, bot_black = -2, bot_white = 1;
    cv::Point2d tl, tr, bl, br;      // ideal (undistorted) once refined
    cv::Point2d tl0, tr0, bl0, br0;  // near: the template's corners (raw), kept when refined
    int sides = 0;  // the silhouettes refineBox found: 1 left, 2 right
    // The corners as each side's own edge fit places them (tl, tr, bl, br): the shape check's
    // evidence, one side's independent of the other's.
    std::array<cv::Point2d, 4> own;
    bool has_tr = false, has_bl = false;
  };
  // Binarises g: the noise, the tiles' min and max, then thresholdTiles(g, false).
  void binarise(const cv::Mat& g);
  // bin_ from the tiles' min and max: each tile's threshold from the smallest neighbourhood
  // holding a real black and white (3x3 tiles and up; columns: first the tile's column, 1x3).
  void thresholdTiles(const cv::Mat& g, bool columns);
  // The second look's bin_ in the columns `cols` (index x / scan_step): each pixel's threshold
  // from a window 3 px wide and 25, 49 or 97 px tall (the smallest that holds a real black
  // and white); elsewhere (none does) as it was.
  void thresholdColumns(const cv::Mat& g, const std::vector<char>& cols);
  void thresholdColumnStrip(const cv::Mat& g, int x0, int x1);  // columns x0..x1 of those
  // The second look's last bin_, from each column's profile: its valleys (darker by the
  // contrast than both sides, a real black) black out to the middle of their nearest steps.
  void thresholdEdges(const cv::Mat& g);
  // only: the scanned columns (index x / scan_step) to read, all when null.
  void scanColumns(std::vector<ColumnHit>& far_hits, std::vector<ColumnHit>& near_hits,
                   const std::vector<char>* only = nullptr);
  void findFar(const std::vector<ColumnHit>& hits, Detection& out);
  void findNear(const std::vector<ColumnHit>& hits, Detection& out);
  // The near cluster's end hits (left, right) less its columns beside the can, and how far
  // out its corners can lie (lo, hi: the limbs where found, px).
  struct NearEnds {
    int left, right, lo, hi;
  };
  NearEnds trimNearEnds(const std::vector<ColumnHit>& hits, const std::vector<int>& members,
                        int left, int right);
  // Refines the box's corners; returns which of tl (bit 0) and br (bit 1) it could place (the
  // others keep the silhouette line at their approximate row).
  int refineBox(Box& box) const;
  // Far: the refined box (refineBox's result `refined`) is the image of a can's pattern.
  bool canShaped(const Box& box, int refined) const;
  // f found, with the box's corners (ideal) and their raw positions.
  void setFound(const Box& box, Features& f) const;
  // A point of the processed image (raw) in the ideal pinhole image, and back.
  cv::Point2d ideal(cv::Point2d raw) const;
  cv::Point2d rawOf(cv::Point2d ideal) const;
  // The silhouette at column x0 (dir -1 left, +1 right) is one straight side; the middle band
  // is read at mid_margin of its height (its solid margin, clear of the stripes).
  bool straightSide(const int* edges, int nbands, int x0, int dir, double mid_margin) const;
  double aspectError(double w, double h, double aspect) const;  // relative, vs expected
  // Far: V3 between the columns L and R shows the stripes of `spec` (where they can be seen).
  bool farStripesAgree(const std::vector<ColumnHit>& hits, const std::vector<int>& members,
                       const ColumnHit& L, const ColumnHit& R, const TargetSpec& spec);
  bool aspectPossible(const int* edges_l, int xl, const int* edges_r, int xr, int bot,
                      double aspect, double tol) const;
  double threshAt(int x, int y) const;
  void toInput(Features& f) const;  // processing -> input pixel coordinates, and depths

  DetectorConfig cfg_;
  double scale_ = 1.0;  // input pixels per processing pixel
  int tile_ = 8;        // threshold tile at the processing resolution
  int min_contrast_ = 0;  // the contrast a tile needs for an edge (noise-aware; binarise sets it)
  int noise_contrast_ = 0;  // 8 x the image's noise (0 when quiet)
  int contrast_ = 24;       // the contrast an edge of the print needs in this look
  CameraModel cam_;     // at the processing resolution
  cv::Mat small_, grey_, bin_, bin_first_, tmin_, tmax_, thr_, lvl_min_[3], lvl_max_[3];
  cv::Mat col_pad_, col_work_[2], col_min_[3], col_max_[3];  // thresholdColumns' windows
  cv::Mat edge_t_, edge_bin_;  // thresholdEdges' transposed image and binary
  std::vector<std::vector<Run>> columns_;
  std::vector<int> scan_start_;       // scanColumns: each column's current run start
  std::vector<uint64_t> scan_mask_;   // scanColumns: the scanned columns' bytes per 8-px word
  std::vector<Run> runs_;
  std::vector<int> queue_;
  std::vector<std::array<double, 6>> code_expect_;  // per family member: far code ratios
  std::vector<unsigned char> cmin_, cmax_, trow_;
  std::vector<ColumnHit> far_hits_, near_hits_;
  std::vector<char> second_cols_;  // the second look's columns (scanColumns' only)
  std::vector<int> rowTop_, rowBot_;    // the bar's top and bottom row per column (far: V3's middle)
  std::vector<unsigned char> samples_;  // one row code's binary samples
  std::vector<double> profile_;         // the bar's margins' mean grey per column
  std::vector<double> median_;          // (trimNearEnds' scratch)
};

// OpenCV's lens model on pixel coordinates (origin at the top-left pixel's centre): the raw
// image position of an ideal (pinhole) one, and the inverse (iterated to convergence).
cv::Point2d distortPoint(const CameraModel& cam, const Lens& lens, cv::Point2d ideal);
cv::Point2d undistortPoint(const CameraModel& cam, const Lens& lens, cv::Point2d raw);

// Convenience: one-shot detection with a temporary Detector.
Detection detect(const cv::Mat& grey8, const DetectorConfig& config);

// An image of 1, 3 or 4 channels and any depth as the detector's 8-bit grey (16-bit scaled by
// 1/257) in `grey`, which shares the image's data when it is 8-bit grey already.
void toGrey8(const cv::Mat& image, cv::Mat& grey);
// The camera c assumed for a width x height image without a camera file of its own: focal
// lengths scaled to the width, the principal point at the image's centre.
CameraModel centredOn(const CameraModel& c, int width, int height);

// Depth of a silhouette pair on the cylinder (3.2): camera z of the points at the left and
// right silhouettes uL, uR (px) of a cylinder of radius R, with the camera's lx, cx.
// Cylinder model: d = R / sin(half angle), z = sqrt(d^2 - R^2) cos(theta). Thesis model:
// z = lx * 2R / (uR - uL) for both.
struct PairDepth {
  double left = 0, right = 0, axis = 0;  // m
};
PairDepth silhouetteDepth(double uL, double uR, double R, double lx, double cx, DepthModel model);
// The cylinder model with the camera's tilt: the rays through the silhouette points (undistorted
// pixels, u and v) are levelled with its pitch and roll (w = Rx(pitch) Rz(-roll) r; camera x
// right, y down, z forward) so that the can's axis is vertical, as the model assumes; the depths
// are the camera z of the tangent points. Level, on the centre row, it is the model above.
PairDepth silhouetteDepth(cv::Point2d left, cv::Point2d right, double R, const CameraModel& cam,
                          double pitch, double roll);

// Camera calibration from one view at a known distance (3.4, 3.5): lx = z (u2-u1)/W and
// ly = z (v2-v1)/H, with W, H the target's true width and height between the far corners and z
// their depth; `axis_distance` is the camera-to-axis distance (m). Returns false if the view is
// unusable.
bool calibrateFromView(const Features& far, const TargetSpec& spec, double axis_distance,
                       double* lx, double* ly);

}  // namespace visgrasp::vision
