#pragma once
// The simulated camera's "rendered" mode: a ray-cast 8-bit grey image of the target on its can,
// standing on the floor or a table, in front of a wall (docs/rendering.md).
//
// Pinhole camera of config/models.h, no distortion: pixel (u, v) (origin at the top-left pixel's
// centre) sees the ray d_c = ((u - cx) / lx, (v - cy) / ly, 1) from the camera centre; pixel
// (i, j) integrates the square [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5]. Grey level =
// offset + gain * radiance (+ noise), radiance = albedo * (ambient + diffuse * max(0, n.l)) (plus
// a highlight on the can's side: Gloss).
#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "config/models.h"
#include "config/params.h"
#include "control/kinematics.h"
#include "sim/target_truth.h"
#include "vision/target_spec.h"

namespace visgrasp {

// A photograph as a texture: its grey levels relative to their mean (so a surface keeps its
// mean albedo), repeated across the plane, box-filtered over a pixel's footprint from its
// summed-area table (docs/rendering.md). Immutable once loaded; shared between scenes.
class PhotoTexture {
 public:
  // An 8-bit grey image of at least 2 x 2 pixels, not all black.
  explicit PhotoTexture(const cv::Mat& grey, std::string path = {});
  // The image at `path` (any format OpenCV reads, converted to grey), loaded once per path and
  // process; throws ConfigError naming `key` and the path when it cannot be read or is unusable.
  static std::shared_ptr<const PhotoTexture> load(const std::string& path, const std::string& key);
  int width() const { return w_; }
  int height() const { return h_; }
  const std::string& path() const { return path_; }
  // The mean of the texture (mean 1) over the texel box [s0, s1] x [t0, t1] (s0 <= s1, t0 <= t1;
  // texel (i, j) covers [i, i + 1] x [j, j + 1], repeated with the image's period), the box first
  // widened to at least one texel each way (so a magnified photo is interpolated bilinearly).
  double box(double s0, double s1, double t0, double t1) const;

 private:
  double integral(double s, double t) const;  // over [0, s] x [0, t], 0 <= s <= w, 0 <= t <= h
  int w_ = 0, h_ = 0;
  std::vector<double> sat_;  // (w + 1) x (h + 1): sums of texel / mean over [0, i] x [0, j]
  std::vector<float> texel_;  // w x h: texel / mean
  std::string path_;
};

// A matte surface with a box-filtered checker texture, albedo * (1 +- contrast), or with a
// photograph (then `contrast` and `tile` are unused): albedo * the photo relative to its mean,
// the photo's width covering `photo_width` metres.
struct SurfaceLook {
  double albedo = 0.5;
  double contrast = 0.0;  // 0..1
  double tile = 0.3;      // checker square size, m
  std::shared_ptr<const PhotoTexture> photo = nullptr;
  double photo_width = 2.0;  // m
  bool operator==(const SurfaceLook&) const = default;
};

// A world-fixed vertical wall: the plane through point_w with horizontal normal_w (unit, pointing
// to the side the camera is on). Disabled: the scene is open (background_albedo beyond).
struct WallSpec {
  bool enabled = false;
  Eigen::Vector3d point_w = Eigen::Vector3d(0, 0, 10);
  Eigen::Vector3d normal_w = Eigen::Vector3d(0, 0, -1);
  SurfaceLook look = {0.6, 0.15, 0.5};
  bool operator==(const WallSpec&) const = default;
};
// The wall `distance` behind the target's axis as seen from `viewer_w` (e.g. the robot's start).
WallSpec wallBehind(const TargetPlacement& place, const Eigen::Vector3d& viewer_w, double distance,
                    const SurfaceLook& look);

// An axis-aligned box in {W} (table top, table legs).
struct BoxSpec {
  Eigen::Vector3d min_w = Eigen::Vector3d::Zero(), max_w = Eigen::Vector3d::Zero();
  double albedo = 0.4;
  bool operator==(const BoxSpec&) const = default;
};
// A table whose top (y = top_y) is a square of half size `half` centred on the axis at (x, z),
// `thickness` thick, on four legs down to the floor.
std::vector<BoxSpec> tableBoxes(double x, double z, double top_y, double floor_y, double half,
                                double thickness, double albedo);

// One directional light plus ambient. `towards_light_w` is the unit vector to the light.
struct LightSpec {
  Eigen::Vector3d towards_light_w = Eigen::Vector3d(0.35, -0.71, -0.61).normalized();
  double ambient = 0.55, diffuse = 0.45;
  bool operator==(const LightSpec&) const = default;
};

// Highlights of the light on the can's side (Blinn-Phong): radiance
// diffuse * strength * max(0, n.h)^shininess is added where n.l > 0 (h: the half vector between
// the directions to the light and to the camera). The aluminium above and below the printed
// sheet, and the sheet (quiet zone and pattern), each have their own. The lid stays matte.
struct Gloss {
  double strength = 0.0;  // 0: matte
  int shininess = 1;      // 1..255
  bool operator==(const Gloss&) const = default;
};

// Everything the camera can see.
struct RenderScene {
  TargetSpec target;
  TargetPlacement placement;  // where the pattern is; the can spans its full can_height
  double support_y = 0.45;    // top of what the can stands on ({W}, y down)
  double floor_y = 0.45;      // floor plane ({W}: +robot.shoulder_height)
  SurfaceLook floor = {0.35, 0.3, 0.3};
  WallSpec wall;
  std::vector<BoxSpec> boxes;  // table (empty when the can stands on the floor)
  LightSpec light;
  Gloss metal_gloss, print_gloss;  // the can's side: aluminium, printed sheet
  double cap_albedo = 0.7;         // the can's top lid (aluminium)
  double background_albedo = 0.8;  // rays that hit nothing (unlit)
  bool operator==(const RenderScene&) const = default;
};

// The scene of the parameters render.*: can standing on the support (placed at (x, z) with the
// pattern centre where it falls), floor at robot.shoulder_height, a table when the support is
// above the floor, the wall render.wall_distance behind the target as seen from viewer_w.
// Photo textures (render.floor_texture, render.wall_texture) are loaded (once per path); throws
// ConfigError naming the key and the path when one cannot be read.
RenderScene makeRenderScene(const ParamSet& p, const TargetSpec& spec, double x, double z,
                            double yaw, double support_y,
                            const Eigen::Vector3d& viewer_w = Eigen::Vector3d::Zero());
// Empty when the scene can be rendered, else what is wrong (e.g. "placement.center_w is NaN").
std::string checkScene(const RenderScene& scene);

// Image formation settings (render.*).
struct RenderOptions {
  double gain = 230.0;                 // grey levels per unit radiance
  double offset = 10.0;                // grey level of radiance 0 (black level)
  double noise_sigma = 2.0;            // Gaussian sensor noise, grey levels
  int blur_samples = 1;                // sub-frames averaged over the exposure (1: no motion blur)
  double exposure_fraction = 1.0 / 3;  // shutter open time / frame interval, 0..1
  int aa = 4;  // edge pixels get aa x aa samples (n-rooks pattern: aa^2 positions)
  static RenderOptions fromParams(const ParamSet& p);
  bool operator==(const RenderOptions&) const = default;
};

enum class RenderStatus { Ok, BadPose, BadCamera, BadScene };
const char* renderStatusText(RenderStatus s);

// Ray-casts frames; keeps its buffers between calls (one per thread of the caller).
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  // Renders the scene seen from wMc into `out` (CV_8UC1, cam.height x cam.width). With
  // opt.blur_samples > 1 and wMc_prev (the camera pose at the previous frame) given, the shutter
  // is open over the last opt.exposure_fraction of the frame interval: averages sub-frames at
  // poses interpolated (slerp, lerp) from wMc_prev to wMc over that stretch, ending at wMc.
  // Takes two values from rng per frame to seed the frame's noise (deterministic for a seed).
  // A frame of the same view as the last one (scene, camera, poses and options other than the
  // noise all equal) reuses its radiance: a still camera costs only the noise.
  // On bad input returns the reason and an all-black frame (an empty one if the camera size is
  // unusable).
  RenderStatus render(const RenderScene& scene, const CameraModel& cam, const Pose& wMc,
                      const RenderOptions& opt, std::mt19937& rng, cv::Mat& out,
                      const Pose* wMc_prev = nullptr);
  // The noise-free radiance image (CV_32FC1, grey levels before noise and rounding).
  RenderStatus renderRadiance(const RenderScene& scene, const CameraModel& cam, const Pose& wMc,
                              const RenderOptions& opt, cv::Mat& out,
                              const Pose* wMc_prev = nullptr);

 private:
  struct FrameBuffers;
  std::unique_ptr<FrameBuffers> buffers_;  // the corner rows and edge batch of accumulateFrame
  cv::Mat accum_;                          // the last frame's radiance
  // What accum_ is the radiance of (when the last frame rendered), noise_sigma ignored.
  struct View {
    RenderScene scene;
    CameraModel cam;
    Pose wMc;
    std::optional<Pose> prev;
    RenderOptions opt;
  };
  std::optional<View> last_;
  std::vector<float> noise_table_;  // sigma x the Gaussian table, for noise_sigma_
  float noise_sigma_ = -1;
};

}  // namespace visgrasp
