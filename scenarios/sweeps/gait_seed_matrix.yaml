# Robustness of the regrasp finger gait (Fig. 10: S1 S2 S1 S3 S1 S4 S1 S5 S1, 4 x 10 deg
# about x) over vision noise x seeds, the controller untouched. Its docs/robustness.md table is
# this sweep's summary.md:
#   ./inhand sweep scenarios/sweeps/gait_seed_matrix.yaml
# The gait has only the regrasp task about x today. Once it turns about other axes, add the
# axis as a linked grid axis beside the noise, e.g.
#   axis:
#     controller.tasks[1].step_rotation: [[0.1745, 0, 0], [0, 0.1745, 0]]
scenario: ../paper/fig10_finger_gait.yaml
name: gait_seed_matrix
set: {outputs.video: false}
rms_metric: orientation.rms_error_rad
metrics:
  - rotation.cumulative_x_rad
  - orientation.rms_error_rad
  - max_displacement_after_release_m
  - fingers.worst.grip_force_rms_error_rel
  - regrasp.state_sequence
grids:
  - noise.vision.position_sigma: [0.0]
    seed: [1]
  - noise.vision.position_sigma: [0.0025, 0.005]
    seed: [1, 2, 3]
