# The rounded boxes (8 mm edges: local_object_matrix.yaml's row; 5 mm: local_offmatrix.yaml's),
# run in the default suite (two runs, seconds): F's distal link touches the box at the
# rotation's peak, and the link reaction (controller.link_reaction in
# scenarios/paper/local_controller.yaml, core/control/local_controller.h) keeps F's pad loaded
# from then on (grip error 0.063 and 0.05 of desired; without it 0.213 and 0.201, out of
# issue 9's 0.2). `ctest -R link_reaction_boxes` asserts both rows with the matrix test's
# thresholds (tests/sweep/object_matrix_test.sh).
scenario: ../paper/fig8_object.yaml
name: link_reaction_boxes
set:
  outputs.video: false
  object.shape: rounded_box
  object.size: [0.048, 0.05, 0.046]
metrics:
  - orientation.rms_error_rad
  - orientation.final_error_rad
  - max_displacement_after_release_m
  - fingers.worst.grip_force_rms_error_rel
grids:
  - object.edge_radius: [0.008, 0.005]
