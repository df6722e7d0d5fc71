# Robustness of the finger gait about any axis (scenarios/paper/gait_sphere.yaml: the 2.5 cm,
# 50 g sphere turned 2 pi about a commanded palm axis, 0.5 cm vision noise) over the axis x
# seeds, one gait controller configuration for all. Its table in docs/robustness.md is this
# sweep's summary.md:
#   ./inhand sweep scenarios/sweeps/gait_axis_matrix.yaml
# Seeds 1-5, as the ctest matrix (ctest --preset long -R GaitMatrix) that checks them against
# its acceptance. More seeds: --seeds 1-5; another axis: one more entry in both lists below.
scenario: ../paper/gait_sphere.yaml
name: gait_axis_matrix
set: {outputs.video: false}
seeds: 1-5
rms_metric: orientation.rms_error_rad
metrics:
  - rotation.about_axis_rad
  - rotation.rate_about_axis_rad_per_s
  - rotation.off_axis_max_rad
  - rotation.cumulative_x_rad
  - rotation.cumulative_y_rad
  - rotation.cumulative_z_rad
  - orientation.rms_error_rad
  - max_displacement_after_release_m
  - fingers.worst.grip_force_rms_error_rel
grid:
  axis:
    label: [+x, -x, +y, -y, +z, -z, xy]
    controller.tasks[1].axis:
      - [1, 0, 0]
      - [-1, 0, 0]
      - [0, 1, 0]
      - [0, -1, 0]
      - [0, 0, 1]
      - [0, 0, -1]
      - [0.7071, 0.7071, 0]
