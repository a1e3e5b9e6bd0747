#include "config/models.h"

#include "config/param_tables.h"

namespace visgrasp {

// Defaults: a small lab robot (the thesis gives no dimensions; see docs/parameters.md).
std::vector<ParamDef> robotParams() {
  return {
      real("robot.L1", "m", 0.40, 0.05, 1.5, "Upper arm length, shoulder to elbow", "cm", 100),
      real("robot.L2", "m", 0.25, 0.05, 1.5, "Forearm length, elbow to camera link", "cm", 100),
      real("robot.L3", "m", 0.15, 0.0, 0.5, "Camera offset from the forearm axis (down)", "cm",
           100),
      angle("robot.theta_x", 0.0, -15, 15, "Camera mounting yaw error about its Y axis"),
      real("robot.shoulder_height", "m", 0.45, 0.05, 2.0, "Shoulder axis height above the floor",
           "cm", 100),
      real("robot.wheel_base", "m", 0.40, 0.05, 2.0, "Distance between the two drive wheels", "cm",
           100),
      real("robot.wheel_radius", "m", 0.075, 0.01, 0.5, "Drive wheel radius", "cm", 100),
      angle("robot.theta1_min", -30, -90, 0, "Shoulder joint lower bound (thesis: -30 deg)"),
      angle("robot.theta1_max", 30, 0, 90, "Shoulder joint upper bound (thesis: +30 deg)"),
      angle("robot.theta2_min", -90, -180, 0, "Elbow joint lower bound"),
      angle("robot.theta2_max", 90, 0, 180, "Elbow joint upper bound"),
      real("robot.v_max", "m/s", 0.30, 0.01, 3.0, "Base forward speed limit"),
      real("robot.w_max", "rad/s", 1.0, 0.01, 10.0, "Base yaw rate limit", "deg/s", 1 / kDeg),
      real("robot.dtheta1_max", "rad/s", 0.8, 0.01, 10.0, "Shoulder joint speed limit", "deg/s",
           1 / kDeg),
      real("robot.dtheta2_max", "rad/s", 1.0, 0.01, 10.0, "Elbow joint speed limit", "deg/s",
           1 / kDeg),
      real("robot.v_accel_max", "m/s^2", 0.5, 0.01, 20.0, "Base forward acceleration limit"),
      real("robot.w_accel_max", "rad/s^2", 2.0, 0.01, 50.0, "Base yaw acceleration limit"),
      real("robot.joint_accel_max", "rad/s^2", 3.0, 0.01, 100.0, "Arm joint acceleration limit"),
      real("robot.joint_time_constant", "s", 0.05, 0.0, 2.0,
           "First-order lag of the arm joint velocity servos"),
      integer("robot.wheel_encoder_cpr", "counts/rev", 4096, 16, 1 << 24,
              "Wheel encoder resolution"),
      integer("robot.joint_encoder_cpr", "counts/rev", 4096, 16, 1 << 24,
              "Arm joint encoder resolution"),
      real("robot.gripper_time", "s", 0.8, 0.0, 10.0, "Time the gripper takes to open or close"),
  };
}

// Defaults: the thesis's calibration (145.03, 149.04 at 160x120), scaled to 640x480.
std::vector<ParamDef> cameraParams() {
  return {
      real("camera.lx", "px", 580.12, 10, 20000, "Focal length over pixel width, f/s_x (3.4)"),
      real("camera.ly", "px", 596.16, 10, 20000, "Focal length over pixel height, f/s_y (3.5)"),
      real("camera.cx", "px", 319.5, 0, 10000, "Principal point, column (from the top-left pixel)"),
      real("camera.cy", "px", 239.5, 0, 10000, "Principal point, row (from the top-left pixel)"),
      integer("camera.width", "px", 640, 16, 8192, "Image width"),
      integer("camera.height", "px", 480, 16, 8192, "Image height"),
      // Lens distortion, OpenCV's model (0: a pinhole camera); optional in a camera file.
      real("camera.k1", "", 0, -5, 5, "Radial distortion k1 (OpenCV model)"),
      real("camera.k2", "", 0, -50, 50, "Radial distortion k2 (OpenCV model)"),
      real("camera.p1", "", 0, -1, 1, "Tangential distortion p1 (OpenCV model)"),
      real("camera.p2", "", 0, -1, 1, "Tangential distortion p2 (OpenCV model)"),
      real("camera.k3", "", 0, -500, 500, "Radial distortion k3 (OpenCV model)"),
  };
}

RobotModel RobotModel::fromParams(const ParamSet& p) {
  RobotModel m;
  m.L1 = p.get("robot.L1");
  m.L2 = p.get("robot.L2");
  m.L3 = p.get("robot.L3");
  m.theta_x = p.get("robot.theta_x");
  m.shoulder_height = p.get("robot.shoulder_height");
  m.wheel_base = p.get("robot.wheel_base");
  m.wheel_radius = p.get("robot.wheel_radius");
  m.theta1_min = p.get("robot.theta1_min");
  m.theta1_max = p.get("robot.theta1_max");
  m.theta2_min = p.get("robot.theta2_min");
  m.theta2_max = p.get("robot.theta2_max");
  m.v_max = p.get("robot.v_max");
  m.w_max = p.get("robot.w_max");
  m.dtheta1_max = p.get("robot.dtheta1_max");
  m.dtheta2_max = p.get("robot.dtheta2_max");
  m.v_accel_max = p.get("robot.v_accel_max");
  m.w_accel_max = p.get("robot.w_accel_max");
  m.joint_accel_max = p.get("robot.joint_accel_max");
  m.joint_time_constant = p.get("robot.joint_time_constant");
  m.wheel_encoder_cpr = p.getInt("robot.wheel_encoder_cpr");
  m.joint_encoder_cpr = p.getInt("robot.joint_encoder_cpr");
  m.gripper_time = p.get("robot.gripper_time");
  return m;
}

CameraModel CameraModel::fromParams(const ParamSet& p) {
  CameraModel c;
  c.lx = p.get("camera.lx");
  c.ly = p.get("camera.ly");
  c.cx = p.get("camera.cx");
  c.cy = p.get("camera.cy");
  c.width = p.getInt("camera.width");
  c.height = p.getInt("camera.height");
  return c;
}

}  // namespace visgrasp
