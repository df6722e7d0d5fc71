# Robustness of the finger gait over objects (issue 10): scenarios/paper/gait_object.yaml (the
# task of gait_sphere.yaml: 2 pi about +x at a commanded 0.5 rad/s, 0.5 cm vision noise) with ONE gait
# controller configuration (scenarios/paper/gait_controller.yaml), only the object block
# changing: one factor at a time around the paper's sphere (r 2.5 cm, 50 g, friction 1.0), the
# ellipsoid (semi-axes 2.5 x 3 x 2.2 cm, 6 cm long) and capsules of the same size along x and y
# (issue 10: "ellipsoid and capsules ... of the same size"): r 2.2 cm, height 1.6 cm (the
# cylinder part; 6.0 cm long in all). The local matrix's longer capsule (height 4 cm, 8.4 cm
# long) along y drops in the gait: docs/robustness.md. The paper's cylinder (r 2.5 cm,
# h 9 cm, 80 g) about its axis (palm x) over noise seeds 1-5. Its docs/robustness.md table is
# this sweep's summary.md;
# `ctest --preset long -R gait_object_matrix` runs it and asserts every row: outcome ok, no
# drop, >= 2 pi about the commanded axis (x).
#   ./inhand sweep scenarios/sweeps/gait_object_matrix.yaml
# Friction: MuJoCo takes the larger of the two geoms' coefficients, so the friction axis sets
# the pads' (hand.friction), the finger links' (hand.link_friction) and the object's together.
scenario: ../paper/gait_object.yaml
name: gait_object_matrix
set: {outputs.video: false}
rms_metric: orientation.rms_error_rad
metrics:
  - rotation.about_axis_rad
  - rotation.rate_about_axis_rad_per_s
  - rotation.off_axis_max_rad
  - max_displacement_after_release_m
  - max_non_pad_contacts
grids:
  - object.radius: [0.02, 0.03]
  - object.mass: [0.02, 0.05, 0.1, 0.15]
  - friction:
      hand.friction: [0.7, 1.0, 1.2]
      hand.link_friction: [0.7, 1.0, 1.2]
      object.friction[0]: [0.7, 1.0, 1.2]
  - shape:
      label: [ellipsoid]
      object.shape: [ellipsoid]
      object.semi_axes: [[0.025, 0.03, 0.022]]
  - shape:
      label: [capsule_x, capsule_y]
      object.shape: [capsule, capsule]
      object.radius: [0.022, 0.022]
      object.height: [0.016, 0.016]
      object.rpy: [[0, 1.5707963267948966, 0], [1.5707963267948966, 0, 0]]
  # the paper's cylinder, its axis along the palm normal x, held with the grasp 1 cm from its
  # centre (its near end 5 cm from the palm)
  - shape:
      label: [cylinder9cm]
      object.shape: [cylinder]
      object.radius: [0.025]
      object.height: [0.09]
      object.rpy: [[0, 1.5707963267948966, 0]]
      object.mass: [0.08]
      object.position: [[0.095, 0.0, 0.045]]
    seed: [1, 2, 3, 4, 5]
