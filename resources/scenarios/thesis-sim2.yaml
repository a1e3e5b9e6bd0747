%YAML:1.0
---
# The thesis's simulation 2 (sec. 4.2.1, Fig. 4.5): robot at the origin, target at (1, 0.05, 5) m
# in the start frame, desired features taken with the target 1 m ahead, 30 frames/s, features
# always detected; the true depth of each point (smaller arm overshoot in the thesis).
scenario:
   name: thesis-sim2
   description: "Thesis simulation 2: as 1, with the true per-point depths"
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
   depth: true
