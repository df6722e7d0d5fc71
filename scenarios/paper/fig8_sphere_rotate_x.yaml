# Paper Fig. 8, action primitive I: the sphere (r 2.5 cm) is grasped from the human, then the
# local manipulation controller rotates it 0 -> 0.2 rad -> 0 about the palm x axis, noise-free.
# Acceptance (ground truth): orientation RMS <= 0.02 rad, final <= 0.01 rad, grip force RMS
# error <= 20 % of the desired force, no drop.
include: [../common/hand.yaml, local_controller.yaml]
name: fig8_sphere_rotate_x
description: local manipulation, sphere rotated 0 -> 0.2 -> 0 rad about x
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
      name: rotate 0.2 rad about x and back
      fingers: [T, F, M, R]
      interpolation: min_jerk
      motion:
        - {rotation: [0.2, 0.0, 0.0], duration: 2.0}
        - {rotation: [0.0, 0.0, 0.0], duration: 2.0}
      settle: 1.0
