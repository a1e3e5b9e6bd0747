%YAML:1.0
---
robot:
   # Upper arm length, shoulder to elbow (0.05 to 1.5 m (5 to 150 cm))
   L1: 0.4
   # Forearm length, elbow to camera link (0.05 to 1.5 m (5 to 150 cm))
   L2: 0.25
   # Camera offset from the forearm axis (down) (0 to 0.5 m (0 to 50 cm))
   L3: 0.15
   # Camera mounting yaw error about its Y axis (-0.2617993877991494 to 0.2617993877991494 rad (-15 to 15 deg))
   theta_x: 0
   # Shoulder axis height above the floor (0.05 to 2 m (5 to 200 cm))
   shoulder_height: 0.45
   # Distance between the two drive wheels (0.05 to 2 m (5 to 200 cm))
   wheel_base: 0.4
   # Drive wheel radius (0.01 to 0.5 m (1 to 50 cm))
   wheel_radius: 0.075
   # Shoulder joint lower bound (thesis: -30 deg) (-1.5707963267948966 to 0 rad (-90 to 0 deg))
   theta1_min: -0.5235987755982988
   # Shoulder joint upper bound (thesis: +30 deg) (0 to 1.5707963267948966 rad (0 to 90 deg))
   theta1_max: 0.5235987755982988
   # Elbow joint lower bound (-3.141592653589793 to 0 rad (-180 to 0 deg))
   theta2_min: -1.5707963267948966
   # Elbow joint upper bound (0 to 3.141592653589793 rad (0 to 180 deg))
   theta2_max: 1.5707963267948966
   # Base forward speed limit (0.01 to 3 m/s)
   v_max: 0.3
   # Base yaw rate limit (0.01 to 10 rad/s (0.572958 to 572.958 deg/s))
   w_max: 1
   # Shoulder joint speed limit (0.01 to 10 rad/s (0.572958 to 572.958 deg/s))
   dtheta1_max: 0.8
   # Elbow joint speed limit (0.01 to 10 rad/s (0.572958 to 572.958 deg/s))
   dtheta2_max: 1
   # Base forward acceleration limit (0.01 to 20 m/s^2)
   v_accel_max: 0.5
   # Base yaw acceleration limit (0.01 to 50 rad/s^2)
   w_accel_max: 2
   # Arm joint acceleration limit (0.01 to 100 rad/s^2)
   joint_accel_max: 3
   # First-order lag of the arm joint velocity servos (0 to 2 s)
   joint_time_constant: 0.05
   # Wheel encoder resolution (16 to 16777216 counts/rev)
   wheel_encoder_cpr: 4096
   # Arm joint encoder resolution (16 to 16777216 counts/rev)
   joint_encoder_cpr: 4096
   # Time the gripper takes to open or close (0 to 10 s)
   gripper_time: 0.8
