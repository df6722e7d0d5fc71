# Large-scale rotation (paper §II.C, Fig. 4) of the paper's cylinder (r 2.5 cm, h 9 cm, 80 g, as
# Fig. 8's) about its axis, which lies along the palm normal x: 20 gait periods of 10 deg (five
# regrasp cycles: R, M, F and T in turn become the exploration finger at 0.1 N, slide back to
# their comfortable contact while the other three rotate the object a step, and grip again),
# on the one gait grasp of gait_controller.yaml (every gait scenario's). The human holds the
# cylinder with the grasp 1.5 cm from its centre of mass (its near end 5 cm from the palm).
# The task is the rotate task (issue 10: its guards end on the sensed events instead of the
# convergence dwell), 3.49 rad at a commanded 0.5 rad/s. KNOWN LIMIT, the same gait as a
# regrasp task (step_duration 1.0, the convergence dwells): the cylinder drops after about 1.3
# rad: in S5 (T, the finger below, exploring) F and R hold the 80 g by friction and the
# cylinder sags 5 mm while they do; the longer the three-finger phases, the larger the sag (a
# rotate task at 0.17 rad/s drops at 29 s too). Finger links touching the object are sensed
# (the link skin, SensorFrame::link_tactile) and the planner gives that finger an exploration
# period (RegraspPlanner::React).
# Acceptance (ground truth): cumulative rotation about x >= pi, no drop.
include: [../common/hand.yaml, gait_controller.yaml]
name: large_scale_cylinder_x
description: repeated regrasp cycles rotate the 9 cm cylinder by more than pi about its axis (x)
seed: 1
duration: 30.0
hand:
  # fingers open 2 cm outside the gait grasp
  initial_q:
    T: [-0.128, -0.007, 0.367, 1.183]
    F: [-0.264, 0.301, 1.302, 1.185]
    M: [-0.146, 0.871, -0.081, -0.073]
    R: [0.088, 0.015, 1.368, 0.540]
object:
  shape: cylinder
  radius: 0.025
  height: 0.09
  rpy: [0.0, 1.5707963267948966, 0.0]
  mass: 0.08
  friction: [1.0, 0.0, 0.0001]
  position: [0.095, 0.0, 0.045]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
controller:
  tasks:
    - {type: hold, duration: 0.5}
    - {type: rotate, axis: [1, 0, 0], angle: 3.49, rate: 0.5}
    - {type: hold, duration: 1.0}
