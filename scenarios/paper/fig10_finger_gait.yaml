# Paper Fig. 10 / Fig. 4: one period of finger role switching by the regrasp FSM. R, M, F and
# T in turn become the exploration finger (0.1 N), slide back to their comfortable contact
# while the other three rotate the sphere 10 deg about x, and grip again. The grasp is the
# gait grasp of gait_controller.yaml (any three fingers hold the sphere).
# Acceptance (ground truth): state sequence S1 S2 S1 S3 S1 S4 S1 S5 S1, no drop.
include: [../common/hand.yaml, gait_controller.yaml]
name: fig10_finger_gait
description: one regrasp cycle (A4 A2 A3 A7 A5 A6 A10 A8 A9 A13 A11 A12) on the sphere
seed: 1
duration: 13.0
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
      cycles: 1
      step_rotation: [0.1745, 0.0, 0.0]
      step_duration: 1.0
      action_timeout: 2.0
    - {type: hold, duration: 1.0}
