# Local manipulation (paper §II.A, action primitive I about another axis): the sphere (r 2.5 cm)
# is grasped from the human, then rotated 0 -> 0.2 rad -> 0 about the palm z axis, noise-free.
# Acceptance (ground truth): orientation RMS <= 0.02 rad, final <= 0.01 rad, no drop.
include: [../common/hand.yaml, local_controller.yaml]
name: local_rotate_z
description: local manipulation, sphere rotated 0 -> 0.2 -> 0 rad about z
seed: 1
duration: 9.0
object:
  shape: sphere
  radius: 0.025
  mass: 0.05
  friction: [1.0, 0.0, 0.0001]
  position: [0.085, 0.0, 0.055]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
controller:
  tasks:
    - {type: hold, duration: 1.0}
    - type: manipulate
      name: rotate 0.2 rad about z and back
      fingers: [T, F, M, R]
      interpolation: min_jerk
      motion:
        - {rotation: [0.0, 0.0, 0.2], duration: 2.0}
        - {rotation: [0.0, 0.0, 0.0], duration: 2.0}
      settle: 1.0
