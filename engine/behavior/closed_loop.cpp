#include "behavior/closed_loop.h"

#include "behavior/tick_core.h"

namespace visgrasp {

DetectorPerceiver::DetectorPerceiver(const ParamSet& params, std::optional<TargetFamily> family)
    : detector_([&] {
        vision::DetectorConfig dc = vision::DetectorConfig::fromParams(params);
        if (family) dc.family = *family;
        return dc;
      }()),
      depth_mode_(params.getChoice("sim.depth")) {}

void DetectorPerceiver::setParams(const ParamSet& params) {
  vision::DetectorConfig dc = vision::DetectorConfig::fromParams(params);
  dc.family = detector_.config().family;
  detector_.setConfig(dc);
  depth_mode_ = params.getChoice("sim.depth");
}

Perception DetectorPerceiver::perceive(const Frame& frame, const RobotFeedback& robot) {
  detector_.setCameraTilt(robot.arm.tilt(), 0.0);  // the encoders' camera pitch, for the depths
  detection_ = frame.image.empty() ? vision::Detection{} : detector_.detect(frame.image);
  return perceptionFromDetection(detection_, depth_mode_, frame.truth ? &*frame.truth : nullptr);
}

TickResult ClosedLoop::tick(const SafetyInputs& safety_in, double time, double dt, long index,
                            const std::optional<RobotFeedback>& feedback_override,
                            TickPhases* phases) {
  TickResult r;
  r.frame_result = frames_.next(r.frame);
  if (r.frame_result == FrameProvider::Result::Ended) return r;
  if (r.frame_result == FrameProvider::Result::Dropped) {
    if (robot_) robot_->advance(dt);
    return r;
  }
  const bool have_frame = r.frame_result == FrameProvider::Result::Frame;
  if (phases) phases->framed();
  if (feedback_override)
    r.feedback = *feedback_override;
  else if (robot_)
    r.feedback = robot_->feedback();
  if (have_frame) r.seen = perceiver_.perceive(r.frame, r.feedback);
  r.seen.frame_age = r.frame.age;
  if (phases) phases->perceived();

  SafetyInputs safety = safety_in;
  safety.frame_missing = !have_frame;
  r.decision = arbiter_.tick(r.seen, r.feedback, safety, time, dt);
  if (phases) phases->decided();
  const bool halt = safety.estop || safety.held;
  if (robot_) {
    if (halt)
      robot_->stop();
    else
      robot_->send(r.decision.u, r.decision.close_gripper, ++seq_);
  }
  const TargetTruth* truth = r.frame.truth ? &*r.frame.truth : nullptr;
  r.record = makeTickRecord(time, index, r.seen, r.decision, r.feedback, truth);
  if (halt) r.record.u.setZero();
  if (r.frame.true_base) r.record.base = *r.frame.true_base;  // the simulator knows the true pose
  r.events = arbiter_.takeEvents();
  if (robot_) robot_->advance(dt);
  return r;
}

}  // namespace visgrasp
