#pragma once
// Subsumption arbitration of the grasp (thesis 4.3, docs/behaviours.md), highest layer first:
// Safety > Avoid > Grasp > Approach_near > Approach_far > Search > Idle. One tick per frame;
// plain values in, one command out; every switch is an event with its reason.
#include <Eigen/Core>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "behavior/tick_record.h"
#include "config/params.h"
#include "config/types.h"
#include "control/control_law.h"

namespace visgrasp {

// What the vision (or the ideal camera) reported for this frame.
struct Perception {
  bool far_found = false, near_found = false;
  Eigen::Vector4d far = Eigen::Vector4d::Zero(), near = Eigen::Vector4d::Zero();  // [tl br], px
  Eigen::Vector2d far_depths = Eigen::Vector2d::Zero();                           // m
  Eigen::Vector2d near_depths = Eigen::Vector2d::Zero();                          // m
  int id = -1;
  double frame_age = 0.0;  // s between the frame's capture and this tick
};

// The desired features of both behaviours with the camera tilt at capture.
struct DesiredFeatures {
  Eigen::Vector4d far = Eigen::Vector4d::Constant(NAN), near = Eigen::Vector4d::Constant(NAN);
  double far_tilt = 0.0, near_tilt = 0.0;
  bool hasFar() const { return far.allFinite(); }
  bool hasNear() const { return near.allFinite(); }
};

struct BehaviorConfig {
  LawConfig far, near;
  double far_threshold = 8.0, near_threshold = 8.0;  // 1-norm, px
  int near_enter_frames = 3, near_exit_frames = 10;  // hysteresis of the far/near switch
  double lost_hold = 0.5;                            // s of prediction after the features are lost
  bool search = false;                               // turn in place to find the target when lost
  double search_rate = 0.3;                          // rad/s
  double stale_frame_age = 0.3;                      // s: older frames mean Safety stops the robot
  double latency = 0.0;                              // s, known capture-to-motors time
  double avoid_distance = 0.0;                       // m: a range reading below stops (0 = off)
  bool avoid_turn = false;                           // turn away instead of stopping
  double avoid_turn_rate = 0.4;                      // rad/s
  double grasp_distance = 0.05;                      // m driven forward (odometry) before closing
  double grasp_speed = 0.05;                         // m/s
  double grasp_timeout = 4.0;                        // s for the gripper to close
  bool track_moving = true;                          // feed the target's own image motion forward
  double track_filter = 0.3;                         // s, time constant of that estimate
  int target_id = -1;                                // servo to this ID only (-1: any)

  static BehaviorConfig fromParams(const ParamSet& p);
};

// What an event says: an English format with %1, %2... for its arguments. The window shows it
// translated (context "visgrasp::events": lupdate reads the formats from arbiter.cpp).
struct EventMessage {
  EventMessage(const char* f = "", std::vector<std::string> a = {})
      : format(f), args(std::move(a)) {}
  const char* format;
  std::vector<std::string> args;
  std::string text() const;  // the format with its arguments in place
};

struct BehaviorEvent {
  double time = 0.0;
  std::string kind;                                     // "switch", "grasp", "lost", "safety"...
  EventMessage message;                                 // what it says; a switch's reason
  Behavior from = Behavior::Idle, to = Behavior::Idle;  // a switch's behaviours
  std::string text() const;                             // in English (events.csv, the command line)
};
// A switch's text from its behaviours' names and its reason (marked for lupdate in arbiter.cpp).
extern const char* const kSwitchFormat;

// Reached: the far goal was reached and there is no near goal (the thesis's approach runs).
enum class Outcome { Running, Reached, Grasped, Missed, GripperTimeout, TargetLost, Stopped };
const char* outcomeName(Outcome o);  // "running", "grasped", "missed", ...

struct Decision {
  Command u = Command::Zero();
  bool close_gripper = false;
  Behavior behavior = Behavior::Idle;
  ControlOutput control;  // of the approach behaviour that ran (if any)
  Eigen::Vector4d features =
      Eigen::Vector4d::Constant(NAN);  // what the law used (may be predicted)
  Eigen::Vector4d desired = Eigen::Vector4d::Constant(NAN);
  Eigen::Vector2d depths = Eigen::Vector2d::Constant(NAN);
  double tilt_desired = NAN;
  bool predicted = false;
  Outcome outcome = Outcome::Running;
};

// Safety inputs that come from the operator or the runtime rather than from a frame.
struct SafetyInputs {
  bool estop = false;
  bool frame_missing = false;  // no new frame this tick (source ended or stalled)
  bool held = false;           // the runtime holds the robot until the operator presses Start
};

class Arbiter {
 public:
  Arbiter(const RobotModel& robot, const CameraModel& camera, const BehaviorConfig& config);

  // Parameters, models and desired features change here, between ticks.
  void setConfig(const BehaviorConfig& config);
  // The robot and camera model the laws, the prediction and the feedforward use (a profile or
  // camera file loaded while running).
  void setModels(const RobotModel& robot, const CameraModel& camera);
  void setDesired(const DesiredFeatures& desired) { desired_ = desired; }
  const DesiredFeatures& desired() const { return desired_; }
  const BehaviorConfig& config() const { return config_; }
  // Starts over (a new run): Approach from scratch, gripper open.
  void reset();

  Decision tick(const Perception& seen, const RobotFeedback& robot, const SafetyInputs& safety,
                double time, double dt);

  // Events since the last call.
  std::vector<BehaviorEvent> takeEvents();
  Outcome outcome() const { return outcome_; }

 private:
  void switchTo(Behavior b, double time, const EventMessage& reason);
  void note(double time, const char* kind, const EventMessage& message);
  Decision approach(bool near, const Perception& seen, const RobotFeedback& robot, double time,
                    double dt);

  RobotModel robot_;
  CameraModel camera_;
  BehaviorConfig config_;
  DesiredFeatures desired_;
  IbvsController far_, near_;
  Behavior active_ = Behavior::Idle;
  Outcome outcome_ = Outcome::Running;
  std::vector<BehaviorEvent> events_;
  int near_seen_ = 0, near_missed_ = 0;
  bool near_mode_ = false;
  // Prediction while lost and the moving-target estimate, per feature set in use.
  bool have_last_ = false;
  bool last_near_ = false;
  Eigen::Vector4d last_features_ = Eigen::Vector4d::Zero();
  Eigen::Vector2d last_depths_ = Eigen::Vector2d::Ones();
  double last_seen_time_ = -1e9;
  Eigen::Vector4d target_rate_ = Eigen::Vector4d::Zero();  // px/s, the target's own motion
  Command last_u_ = Command::Zero();
  RobotFeedback last_robot_;
  double last_robot_time_ = 0.0;
  bool have_last_robot_ = false;
  // Commands sent in the last 2 s (time, u): those within the latency are on their way.
  std::deque<std::pair<double, Command>> sent_;
  // What the commands sent in [from, to] move (each holds until the next, a lost frame sends
  // none, the last until `now`), integrated: m, rad.
  Command sentMotion(double from, double to, double now) const;
  // Grasp.
  BasePose grasp_start_;
  double grasp_close_time_ = 0.0;
  bool grasp_closing_ = false;
  double grasp_drive_start_ = -1;  // s: the grasp's first forward command (-1: not yet)
  double grasp_latency_ = -1;      // s: measured from the drive's onset (-1: not yet)
  double grasp_depth_ = NAN;       // m: the near features' depth when the grasp began
  double grasp_seen_driven_ = 0;   // m: the drive as the near features last showed it
  double grasp_seen_odometry_ = 0;  // m: the odometry then
  bool grasp_was_still_ = false;   // the odometry showed less than half the drive's speed
  double search_dir_ = 1.0;
};

}  // namespace visgrasp
