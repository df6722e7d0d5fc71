# Objects and conditions BEYOND the local object matrix (local_object_matrix.yaml, issue 9's
# rows): the same Fig. 8 task and the same controller file, with objects no other scenario
# covers (sizes and masses between the matrix's, other friction, ellipsoids long along x and z,
# a tilted capsule, a smaller and a heavier box, a rounded box with 5 mm edges, a short
# cylinder, combinations of size, weight and friction, and 0.5 cm + 0.05 rad vision noise at
# seeds the matrix does not use). Not asserted by a test: it measures how far the one
# controller configuration carries; docs/robustness.md shows its table
# (tests/sweep/readme_tables.sh), judged with the matrix test's bounds.
scenario: ../paper/fig8_object.yaml
name: local_offmatrix
set: {outputs.video: false}
metrics:
  - orientation.rms_error_rad
  - orientation.final_error_rad
  - max_displacement_after_release_m
  - fingers.worst.grip_force_rms_error_rel
grids:
  - object.radius: [0.0225, 0.0275]
  - object.mass: [0.075, 0.12, 0.175, 0.225]
  - friction:
      hand.friction: [0.6, 0.8]
      hand.link_friction: [0.6, 0.8]
      object.friction[0]: [0.6, 0.8]
  - shape:
      label: [ellipsoid_x, ellipsoid_z]
      object.shape: [ellipsoid, ellipsoid]
      object.semi_axes: [[0.03, 0.025, 0.022], [0.022, 0.025, 0.03]]
  - shape:
      label: [capsule_tilt]
      object.shape: [capsule]
      object.radius: [0.022]
      object.height: [0.04]
      object.rpy: [[0.5, 0.5, 0]]
  - shape:
      label: [box_small, box_100g]
      object.shape: [box, box]
      object.size: [[0.04, 0.045, 0.042], [0.048, 0.05, 0.046]]
      object.mass: [0.05, 0.1]
  - shape:
      label: [rbox_e5mm]
      object.shape: [rounded_box]
      object.size: [[0.048, 0.05, 0.046]]
      object.edge_radius: [0.005]
  - shape:
      label: [cylinder_h5]
      object.shape: [cylinder]
      object.radius: [0.025]
      object.height: [0.05]
  - combo:
      label: [r275_80g_mu08, r2_150g, r35_200g, r25_150g_mu07]
      object.radius: [0.0275, 0.02, 0.035, 0.025]
      object.mass: [0.08, 0.15, 0.2, 0.15]
      hand.friction: [0.8, 1.0, 1.0, 0.7]
      hand.link_friction: [0.8, 1.0, 1.0, 0.7]
      object.friction[0]: [0.8, 1.0, 1.0, 0.7]
  - noise:
      label: [p5mm_o50mrad]
      noise.vision.position_sigma: [0.005]
      noise.vision.orientation_sigma: [0.05]
    seed: [6, 7, 8]
