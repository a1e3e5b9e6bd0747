%YAML:1.0
---
# The demo (make demo, visgrasp with no arguments): the thesis's experiment (sec. 4.2.2, Fig. 4.6-4.7): target at about (0.32, 0.37, 1.26) m,
# desired features taken with the target 30 cm ahead; the robot stops on a feature-error
# threshold. Near features taken 15 cm from the axis (12 cm from the can) for the grasp (sec. 4.3).
scenario:
   name: demo
   description: "Thesis experiment: target at (0.32, 0.37, 1.26) m, desired at 30 cm"
   duration: 60
   frame_rate: 30
   seed: 1
# turned 0.3 rad towards the target so that it starts in view (our arm reaches further forward
# than the thesis's, which brings the camera closer to the target)
robot_start:
   x: 0
   z: 0
   heading: 0.3
   theta1: -0.25
   theta2: -0.1
target:
   spec: default.yaml
   position: [ 0.32, 0.37, 1.26 ]
desired:
   # the camera 3 cm above the pattern centre, tilted down 0.1 rad, 0.30 m from the axis
   far:
      distance: 0.30
      height: -0.03
      tilt: -0.1
   near:
      distance: 0.15
      height: -0.03
      tilt: -0.1
sim:
   camera: rendered
   depth: width
