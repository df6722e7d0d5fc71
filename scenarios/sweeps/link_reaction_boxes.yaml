# The boxes the link laws keep off their fingers' last links, run in the default suite (three
# runs, seconds; scenarios/paper/local_controller.yaml, core/control/local_controller.h):
# - the rounded boxes (8 mm edges: local_object_matrix.yaml's row; 5 mm: local_offmatrix.yaml's):
#   F's distal link touches the box at the rotation's peak, and the link reaction
#   (controller.link_reaction) keeps F's pad loaded from then on (grip error 0.063 and 0.05 of
#   desired; without it 0.213 and 0.201, out of issue 9's 0.2);
# - the sharp box (local_object_matrix.yaml's row): F and R grasp its top edges with their last
#   links leaning over the edge's plane, and the link lean (controller.link_lean) carries the
#   grasp as fixed to the object from the start (RMS 0.0027 rad; without it `stuck`, 0.228).
# `ctest -R link_reaction_boxes` asserts every row with the matrix test's thresholds
# (tests/sweep/object_matrix_test.sh).
scenario: ../paper/fig8_object.yaml
name: link_reaction_boxes
set:
  outputs.video: false
  object.size: [0.048, 0.05, 0.046]
metrics:
  - orientation.rms_error_rad
  - orientation.final_error_rad
  - max_displacement_after_release_m
  - fingers.worst.grip_force_rms_error_rel
grids:
  - rounded:
      label: [e8mm, e5mm]
      object.shape: [rounded_box, rounded_box]
      object.edge_radius: [0.008, 0.005]
  - sharp:
      label: [box]
      object.shape: [box]
