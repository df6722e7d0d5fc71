# Large-scale rotation (paper §II.C, Fig. 4): 5 regrasp cycles of 4 x 10 deg on the gait grasp
# of gait_cylinder_controller.yaml (at the cylinder's near end). R, M, F and T in turn become
# the exploration finger (0.1 N), slide back to their comfortable contact while the other three
# rotate the object 10 deg about x, and grip again, so the hand's workspace never runs out.
# Acceptance (ground truth): cumulative rotation about x >= pi, no drop. NOT MET: drops in the
# first S5 (see gait_cylinder_controller.yaml).
include: [../common/hand.yaml, gait_cylinder_controller.yaml]
name: large_scale_cylinder_x_noisy
description: as large_scale_cylinder_x with 0.5 cm vision position noise
seed: 1
duration: 45.0
hand:
  # fingers open 2 cm outside the gait grasp
  initial_q:
    T: [-0.182, -0.154, 0.846, 1.5]
    F: [-0.320, 0.297, 1.581, 0.254]
    M: [-0.146, 0.378, 0.679, -0.115]
    R: [0.118, 0.188, 1.322, 0.146]
object:
  shape: cylinder
  radius: 0.025
  height: 0.09
  rpy: [0.0, 1.5707963267948966, 0.0]
  mass: 0.08
  friction: [1.0, 0.005, 0.0001]
  position: [0.108, 0.0, 0.045]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
controller:
  tasks:
    - {type: hold, duration: 0.5}
    - type: regrasp
      cycles: 5
      step_rotation: [0.1745, 0.0, 0.0]
      step_duration: 1.0
      action_timeout: 2.0
    - {type: hold, duration: 1.0}
noise:
  vision: {position_sigma: 0.005, orientation_sigma: 0.0, rate: 30}
