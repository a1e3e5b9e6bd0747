%YAML:1.0
---
# The demo (make demo, visgrasp with no arguments): the thesis's experiment (sec. 4.2.2, Fig. 4.6-4.7): target at about (0.32, 0.37, 1.26) m,
# desired features taken with the target 30 cm ahead; the robot stops on a feature-error
# threshold. Near features taken 12 cm ahead for the grasp (sec. 4.3).
scenario:
   name: demo
   description: "Thesis experiment: target at (0.32, 0.37, 1.26) m, desired at 30 cm"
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
   position: [ 0.32, 0.37, 1.26 ]
desired:
   far:
      distance: 0.30
      theta1: -0.45
      theta2: 0.10
   near:
      distance: 0.12
      theta1: -0.45
      theta2: 0.10
sim:
   camera: rendered
   depth: width
