#pragma once
// The simulator behind the closed loop's interfaces (behavior/closed_loop.h): the world as a
// robot port, its camera poses, the rendered camera as a frame source fed by those poses, and
// the ideal camera as a perceiver. One rig per scenario, for `simulate` and the engine alike.
#include <deque>
#include <memory>
#include <optional>
#include <random>

#include "behavior/closed_loop.h"
#include "sim/render.h"
#include "sim/scenario.h"
#include "sim/world.h"

namespace visgrasp {

// Where the camera is and where the target stands, now.
struct CameraView {
  Pose wMc;
  TargetPlacement target;
  std::optional<BasePose> true_base;  // when the provider knows the truth (the simulated world)
};
class PoseProvider {
 public:
  virtual ~PoseProvider() = default;
  virtual std::optional<CameraView> view() const = 0;  // nullopt: no camera pose (no frames)
};

// The simulated world as the loop's robot: commands in, encoder feedback out, time stepped.
// A command reaches the motors `latency` s after it is sent (the time from the frame's capture
// to the motors, world.latency); the world steps exactly to each command's arrival. stop() acts
// at once and drops the commands on the way.
class WorldRobot : public RobotPort {
 public:
  explicit WorldRobot(const WorldConfig& config, double latency = 0.0)
      : world_(config), latency_(latency) {}
  RobotFeedback feedback() const override;
  void send(const Command& u, bool close_gripper, unsigned seq) override;
  void stop() override;
  void advance(double dt) override;
  const World& world() const { return world_; }

 private:
  struct InFlight {
    double arrives;  // world time, s
    Command u;
    bool close;
  };
  World world_;
  double latency_;
  std::deque<InFlight> in_flight_;
};

// The true camera pose and target of a world.
class WorldPoses : public PoseProvider {
 public:
  explicit WorldPoses(const World& world) : world_(world) {}
  std::optional<CameraView> view() const override;

 private:
  const World& world_;
};

// The ideal camera's frames: no image, only the ground truth of each pose the provider gives,
// seen by the true camera. A share world.frame_drop of the frames is lost (Dropped: no tick),
// drawn from a stream of its own.
class TruthCamera : public FrameProvider {
 public:
  TruthCamera(const Scenario& scenario, const PoseProvider& poses);
  Result next(Frame& frame) override;

 protected:
  // The frame's truth and the pose it was taken from, or why there is none (Ended, Dropped).
  Result truthFrame(Frame& frame, CameraView& view);
  const CameraModel& camera() const { return camera_; }  // the true camera

 private:
  const PoseProvider& poses_;
  double drop_;
  std::mt19937 drop_rng_;
  TargetSpec spec_;
  CameraModel camera_;
};

// The rendered camera (docs/rendering.md): the truth camera's frames (dropped alike) with the
// image of the scenario's scene from each pose, through the true camera's lens distortion.
class RenderedCamera : public TruthCamera {
 public:
  RenderedCamera(const Scenario& scenario, const PoseProvider& poses);
  Result next(Frame& frame) override;

 private:
  RenderScene scene_;
  RenderOptions options_;
  std::mt19937 rng_;
  Renderer renderer_;
  std::optional<Pose> previous_;  // the last frame's camera pose (motion blur)
  cv::Mat pinhole_, lens_x_, lens_y_;  // the true lens: each image pixel's pinhole position
};

// The ideal camera (sim.camera = ideal): the exact corners of the frame's truth as the model's
// camera reads them, with optional noise and dropouts (sim.ideal_*), near features only within
// sim.ideal_near_range, depths as sim.depth says (from the widths with the model's camera and can).
class IdealPerceiver : public Perceiver {
 public:
  explicit IdealPerceiver(const Scenario& scenario);
  Perception perceive(const Frame& frame, const RobotFeedback& robot) override;
  CameraModel camera() const override { return camera_; }

 private:
  CameraModel camera_;  // the model's
  PixelReading reading_;
  IdealOptions options_;
  double near_range_ = 0, radius_ = 0;  // radius: the can's, as its spec says
  int id_ = -1;
  std::string depth_mode_;
  std::mt19937 rng_;
};

// The frame source and perceiver of a scenario's camera (sim.camera): rendered frames through
// the detector, or the ideal camera (rendering its frames too when `images` is set, for display).
struct SimRig {
  std::unique_ptr<FrameProvider> frames;
  std::unique_ptr<Perceiver> perceiver;
};
SimRig makeSimRig(const Scenario& scenario, const PoseProvider& poses, bool images);

// The scenario's desired features (those it has: far, near) with the camera tilt at capture.
DesiredFeatures scenarioDesired(const Scenario& scenario);

}  // namespace visgrasp
