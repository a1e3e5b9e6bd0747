%YAML:1.0
---
# A target moving across the robot's path (the thesis's moving-target experiment, sec. 4.4):
# the can slides sideways at 3 cm/s on a low table while the robot approaches and grasps.
scenario:
   name: moving-target
   description: "Target moving sideways at 3 cm/s"
   duration: 60
   frame_rate: 30
   seed: 1
robot_start:
   x: 0
   z: 0
   heading: 0
   theta1: 0
   theta2: 0
target:
   spec: default.yaml
   position_xz: [ -0.2, 1.6 ]
   table_height: 0.30
   motion: velocity
   velocity: [ 0.03, 0.0 ]
desired:
   # the camera 3 cm above the pattern centre, tilted down 0.1 rad, 0.30 m from the axis
   far:
      distance: 0.30
      height: -0.03
      tilt: -0.1
   # level with the pattern centre, so the bar stays in view between the jaws
   near:
      distance: 0.15
      height: 0.0
      tilt: 0.0
sim:
   camera: rendered
   depth: width
