%YAML:1.0
---
# The thesis's simulation 1 (sec. 4.2.1, Fig. 4.4): robot at the origin, target at (1, 0.05, 5) m
# in the start frame, desired features taken with the target 1 m ahead, 30 frames/s, features
# always detected, depth from the pattern width with both points at one depth.
scenario:
   name: thesis-sim1
   description: "Thesis simulation 1: target at (1, 0.05, 5) m, depth from width"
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
   # the pattern centre, on the can's axis, in the start frame (m; y down)
   position: [ 1.0, 0.05, 5.0 ]
desired:
   far:
      distance: 1.0
      theta1: 0
      theta2: 0
sim:
   camera: ideal
   depth: width
