# As large_scale_cylinder_x.yaml (the paper's 9 cm cylinder) with Gaussian vision position
# noise, sigma 0.5 cm (seeded).
# Acceptance (ground truth): cumulative rotation about x >= pi, no drop.
include: large_scale_cylinder_x.yaml
name: large_scale_cylinder_x_noisy
description: as large_scale_cylinder_x with 0.5 cm vision position noise
noise:
  vision: {position_sigma: 0.005, orientation_sigma: 0.0, rate: 30}
