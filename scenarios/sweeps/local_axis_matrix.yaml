# The local controller about other axes (beyond issue 9's matrix, which turns about x only): the
# Fig. 8 task (scenarios/paper/fig8_object.yaml, 0.2 rad and back, ONE controller file,
# scenarios/paper/local_controller.yaml) about palm y, palm z and the diagonal (x + y)/√2, on
# nine objects: the paper's sphere, a heavy, a slippery, a large and a small one, an
# ellipsoid, a capsule, a rounded and a sharp box. Rows are judged by issue 9's noise-free
# bounds (tests/sweep/object_matrix_test.sh: outcome ok, RMS <= 0.02 rad, final <= 0.01 rad,
# grip-force error <= 20 %); the table in docs/robustness.md is this sweep's summary.md.
#   ./inhand sweep scenarios/sweeps/local_axis_matrix.yaml
scenario: ../paper/fig8_object.yaml
name: local_axis_matrix
set: {outputs.video: false}
metrics:
  - orientation.rms_error_rad
  - orientation.final_error_rad
  - rotation.peak_about_axis_rad
  - fingers.worst.grip_force_rms_error_rel
grids:
  - axis:
      label: [y, z, xy]
      controller.tasks[1].motion[0].rotation: [[0, 0.2, 0], [0, 0, 0.2], [0.1414, 0.1414, 0]]
    object:
      label: [sphere, m150g, mu0.6, r3.5cm_100g, r2cm]
      object.mass: [0.05, 0.15, 0.05, 0.1, 0.05]
      object.radius: [0.025, 0.025, 0.025, 0.035, 0.02]
      hand.friction: [1.0, 1.0, 0.6, 1.0, 1.0]
      hand.link_friction: [1.0, 1.0, 0.6, 1.0, 1.0]
      object.friction[0]: [1.0, 1.0, 0.6, 1.0, 1.0]
  - axis:
      label: [y, z, xy]
      controller.tasks[1].motion[0].rotation: [[0, 0.2, 0], [0, 0, 0.2], [0.1414, 0.1414, 0]]
    shape:
      label: [ellipsoid]
      object.shape: [ellipsoid]
      object.semi_axes: [[0.025, 0.03, 0.022]]
  - axis:
      label: [y, z, xy]
      controller.tasks[1].motion[0].rotation: [[0, 0.2, 0], [0, 0, 0.2], [0.1414, 0.1414, 0]]
    shape:
      label: [capsule_y]
      object.shape: [capsule]
      object.radius: [0.022]
      object.height: [0.04]
      object.rpy: [[1.5707963267948966, 0, 0]]
  - axis:
      label: [y, z, xy]
      controller.tasks[1].motion[0].rotation: [[0, 0.2, 0], [0, 0, 0.2], [0.1414, 0.1414, 0]]
    shape:
      label: [rounded_box, box_small]
      object.shape: [rounded_box, box]
      object.size: [[0.048, 0.05, 0.046], [0.04, 0.045, 0.042]]
