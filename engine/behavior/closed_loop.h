#pragma once
// The closed loop, once: frame -> perception -> arbitration -> command -> robot, one tick per
// frame, over three small interfaces (ViSP's examples run one vpServo loop over either a
// simulated camera or a real robot). The simulator's runs (sim/sim_run.h) and the engine thread
// (runtime/engine.h) both step a ClosedLoop; only what they plug into it differs. Qt-free, no
// clocks: time comes in as an argument.
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "behavior/arbiter.h"
#include "behavior/tick_record.h"
#include "config/params.h"
#include "config/types.h"
#include "vision/detector.h"

namespace visgrasp {

// One camera frame and what is known about it.
struct Frame {
  cv::Mat image;                     // CV_8UC1 (empty for a camera that gives features only)
  std::optional<TargetTruth> truth;  // simulation: the exact features at capture
  std::optional<BasePose> true_base;  // simulation: the base pose at capture (truth)
  double age = 0.0;                  // s from capture to this tick
};

// Where frames come from: a camera, a file, a recorded run, the simulator's rendered camera.
class FrameProvider {
 public:
  // NoFrame: none this tick (a stalled camera: Safety stops the robot); Dropped: lost on the
  // way (no tick at all, the robot keeps its last command); Ended: for good.
  enum class Result { Frame, NoFrame, Dropped, Ended };
  virtual ~FrameProvider() = default;
  virtual Result next(Frame& frame) = 0;
};

// What a frame shows: the target detector, or (simulation) the ideal camera.
class Perceiver {
 public:
  virtual ~Perceiver() = default;
  // `robot`: this tick's robot state (the encoders' camera tilt, for the detector's depths).
  virtual Perception perceive(const Frame& frame, const RobotFeedback& robot) = 0;
  // The detection behind the last perception (empty for the ideal camera), for display.
  virtual const vision::Detection& detection() const { return empty_; }
  // The camera the features are in (pinhole pixels) and its lens, for display.
  virtual CameraModel camera() const = 0;
  virtual vision::Lens lens() const { return {}; }
  // Parameters changed (a tick boundary): vision.*, sim.depth ...
  virtual void setParams(const ParamSet& /*params*/) {}

 private:
  vision::Detection empty_;
};

// The robot the loop drives: the simulated world, a robot behind a serial port, or none.
class RobotPort {
 public:
  virtual ~RobotPort() = default;
  // The latest state the robot reported.
  virtual RobotFeedback feedback() const = 0;
  // One command per tick; `seq` increases by one each tick.
  virtual void send(const Command& u, bool close_gripper, unsigned seq) = 0;
  // Zero velocity now.
  virtual void stop() = 0;
  // Advances simulated time by dt (a simulated robot); no-op for a real one.
  virtual void advance(double /*dt*/) {}
};

// The detector as a Perceiver: the encoders' camera tilt for its depths, and the depths the law
// gets as sim.depth says ("true" only where the frame carries its truth).
class DetectorPerceiver : public Perceiver {
 public:
  // `family`: the targets to look for (empty: vision.* and the default family of the params).
  DetectorPerceiver(const ParamSet& params, std::optional<TargetFamily> family = std::nullopt);
  Perception perceive(const Frame& frame, const RobotFeedback& robot) override;
  const vision::Detection& detection() const override { return detection_; }
  CameraModel camera() const override { return detector_.config().camera; }
  vision::Lens lens() const override { return detector_.config().lens; }
  void setParams(const ParamSet& params) override;

 private:
  vision::Detector detector_;
  std::string depth_mode_;
  vision::Detection detection_;
};

// Marks the phases of a tick for whoever times them (the engine); the loop itself has no clock.
class TickPhases {
 public:
  virtual ~TickPhases() = default;
  virtual void framed() {}     // the frame is in
  virtual void perceived() {}  // perception done
  virtual void decided() {}    // arbitration and law done
};

// What one tick did.
struct TickResult {
  FrameProvider::Result frame_result = FrameProvider::Result::Frame;
  Frame frame;
  Perception seen;
  RobotFeedback feedback;
  Decision decision;
  TickRecord record;
  std::vector<BehaviorEvent> events;
};

class ClosedLoop {
 public:
  // `robot` may be null (no robot: a replay, a camera alone); `feedback_override` then gives the
  // robot state each tick (the recorded joints of a replay), else the state is all zero.
  ClosedLoop(FrameProvider& frames, Perceiver& perceiver, RobotPort* robot, Arbiter& arbiter)
      : frames_(frames), perceiver_(perceiver), robot_(robot), arbiter_(arbiter) {}

  // One tick at `time` (s) of a control period dt (s): frame, robot state, perception, decision,
  // command (a stop while `safety` says e-stop or held), record, then the robot advances by dt.
  // When the frame was Dropped only the robot advances; when the provider has Ended nothing
  // happens (no decision, no command).
  TickResult tick(const SafetyInputs& safety, double time, double dt, long index,
                  const std::optional<RobotFeedback>& feedback_override = std::nullopt,
                  TickPhases* phases = nullptr);

 private:
  FrameProvider& frames_;
  Perceiver& perceiver_;
  RobotPort* robot_;
  Arbiter& arbiter_;
  unsigned seq_ = 0;
};

}  // namespace visgrasp
