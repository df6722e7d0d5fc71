# Paper Fig. 8, the cylinder: as fig8_cylinder_rotate_x.yaml with Gaussian vision position
# noise, sigma 0.5 cm (seeded). The controller is the noise-free one.
# Acceptance (ground truth): orientation RMS <= 0.05 rad, grip force RMS error <= 20 % of the
# desired force, no drop.
include: fig8_cylinder_rotate_x.yaml
name: fig8_cylinder_rotate_x_noisy
description: local manipulation with 0.5 cm vision position noise, cylinder 0 -> 0.2 -> 0 rad about x
noise:
  vision: {position_sigma: 0.005, orientation_sigma: 0.0, rate: 30}
