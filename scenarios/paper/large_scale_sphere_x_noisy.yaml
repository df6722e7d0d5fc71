# As large_scale_sphere_x.yaml with Gaussian vision position noise, sigma 0.5 cm (seeded).
# Acceptance (ground truth): cumulative rotation about x >= 2 pi, no drop.
include: large_scale_sphere_x.yaml
name: large_scale_sphere_x_noisy
description: as large_scale_sphere_x with 0.5 cm vision position noise
noise:
  vision: {position_sigma: 0.005, orientation_sigma: 0.0, rate: 30}
