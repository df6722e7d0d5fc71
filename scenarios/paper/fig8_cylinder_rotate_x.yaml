# Paper Fig. 8, action primitive I: the cylinder (r 2.5 cm, h 9 cm) is grasped from the human,
# then the local manipulation controller rotates it 0 -> 0.2 rad -> 0 about the palm x axis,
# noise-free. The axis lies along y, across the fingers (as hold_cylinder.yaml): T, M, F and R
# touch the curved surface at the set contact points (axis along x would put the cylinder's
# ends into the finger links).
# Acceptance (ground truth): orientation RMS <= 0.02 rad, final <= 0.01 rad, grip force RMS
# error <= 20 % of the desired force, no drop.
include: [../common/hand.yaml, local_controller.yaml]
name: fig8_cylinder_rotate_x
description: local manipulation, cylinder about its axis, rotated 0 -> 0.2 -> 0 rad about x
seed: 1
duration: 9.0
object:
  shape: cylinder
  radius: 0.025
  height: 0.09
  rpy: [1.5707963267948966, 0.0, 0.0]
  mass: 0.08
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
