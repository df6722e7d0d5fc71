# Paper Fig. 8b: as fig8_sphere_rotate_x.yaml with Gaussian vision position noise, sigma 0.5 cm.
# The controller is the noise-free one: its pose estimator (local_controller.yaml) fuses the
# contacts with vision whatever the noise.
# Acceptance (ground truth): orientation RMS <= 0.05 rad, grip force RMS
# error <= 20 % of the desired force, no drop.
include: [../common/hand.yaml, local_controller.yaml]
name: fig8_sphere_rotate_x_noisy
description: local manipulation with 0.5 cm vision position noise, sphere 0 -> 0.2 -> 0 rad about x
seed: 1
duration: 9.0
object:
  shape: sphere
  radius: 0.025
  mass: 0.05
  friction: [1.0, 0.005, 0.0001]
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
noise:
  vision: {position_sigma: 0.005, orientation_sigma: 0.0, rate: 30}
