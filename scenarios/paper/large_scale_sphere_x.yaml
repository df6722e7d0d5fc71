# Large-scale rotation (paper §II.C, Fig. 4): 10 regrasp cycles of 4 x 10 deg on the gait grasp
# of gait_controller.yaml. R, M, F and T in turn become the exploration finger (0.1 N), slide
# back to their comfortable contact while the other three rotate the object 10 deg about x, and
# grip again, so the hand's workspace never runs out.
# Acceptance (ground truth): cumulative rotation about x >= 2 pi, no drop.
include: [../common/hand.yaml, gait_controller.yaml]
name: large_scale_sphere_x
description: repeated regrasp cycles rotate the sphere by more than 2 pi about x
seed: 1
duration: 85.0
hand:
  # fingers open 2 cm outside the gait grasp
  initial_q:
    T: [-0.128, -0.007, 0.367, 1.183]
    F: [-0.264, 0.301, 1.302, 1.185]
    M: [-0.146, 0.871, -0.081, -0.073]
    R: [0.088, 0.015, 1.368, 0.540]
object:
  shape: sphere
  radius: 0.025
  mass: 0.05
  friction: [1.0, 0.0, 0.0001]
  position: [0.08, 0.0, 0.045]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
controller:
  tasks:
    - {type: hold, duration: 0.5}
    - type: regrasp
      cycles: 10
      step_rotation: [0.1745, 0.0, 0.0]
      step_duration: 1.0
      action_timeout: 2.0
    - {type: hold, duration: 1.0}
