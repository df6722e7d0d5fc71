# Paper Fig. 8b: as fig8_sphere_rotate_x.yaml with Gaussian vision position noise, sigma 0.5 cm.
# The controller is the noise-free one: its pose estimator (local_controller.yaml) fuses the
# contacts with vision whatever the noise.
# Acceptance (ground truth): orientation RMS <= 0.05 rad, grip force RMS error <= 20 % of the
# desired force, no drop.
include: fig8_sphere_rotate_x.yaml
name: fig8_sphere_rotate_x_noisy
description: local manipulation with 0.5 cm vision position noise, sphere 0 -> 0.2 -> 0 rad about x
noise:
  vision: {position_sigma: 0.005, orientation_sigma: 0.0, rate: 30}
