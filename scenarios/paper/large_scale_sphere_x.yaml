# Large-scale rotation (paper §II.C): ten regrasp cycles of 4 x 10 deg. R, M, F and
# T in turn become the exploration finger (0.1 N), slide back to their comfortable contact
# while the other three rotate the sphere 10 deg about x, and grip again.
# Acceptance (ground truth): cumulative rotation about x >= 2 pi, no drop.
include: [../common/hand.yaml, local_controller.yaml]
name: large_scale_sphere_x
description: repeated regrasp cycles rotate the sphere by more than 2 pi about x
seed: 1
duration: 140.0
object:
  shape: sphere
  radius: 0.025
  mass: 0.05
  friction: [1.0, 0.005, 0.0001]
  position: [0.085, 0.0, 0.055]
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
