# The sharp box of issue 9's matrix (48 x 50 x 46 mm, 50 g) and its neighbours: each side 2 mm
# shorter or longer, the mass, and the place the human holds it 1 mm off along x, y and z, in
# the Fig. 8 task (scenarios/paper/fig8_object.yaml: 0.2 rad about x and back) with ONE
# controller file (scenarios/paper/local_controller.yaml). It asks whether the matrix's box row
# is held by a margin or by luck: the grasp's fixed set points land F and R on the box's top
# edges, and where their last links lean over the edge (controller.link_lean) the grasp is
# carried as fixed to the object. Rows are judged by issue 9's noise-free bounds
# (tests/sweep/object_matrix_test.sh); `ctest --preset long -R local_box_matrix` runs it, the
# rows out today listed as known out. The table in docs/robustness.md is this sweep's summary.md.
#   ./inhand sweep scenarios/sweeps/local_box_matrix.yaml
scenario: ../paper/fig8_object.yaml
name: local_box_matrix
set:
  outputs.video: false
  object.shape: box
  object.size: [0.048, 0.05, 0.046]
metrics:
  - orientation.rms_error_rad
  - orientation.final_error_rad
  - max_displacement_after_release_m
  - fingers.worst.grip_force_rms_error_rel
grids:
  - size:
      label: [48x50x46, 46x50x46, 50x50x46, 48x48x46, 48x52x46, 48x50x44, 48x50x48]
      object.size: [[0.048, 0.05, 0.046], [0.046, 0.05, 0.046], [0.05, 0.05, 0.046],
                    [0.048, 0.048, 0.046], [0.048, 0.052, 0.046], [0.048, 0.05, 0.044],
                    [0.048, 0.05, 0.048]]
  - object.mass: [0.02, 0.1, 0.15]
  - held:
      label: [x+1mm, y+1mm, z+1mm]
      object.position: [[0.086, 0.0, 0.055], [0.085, 0.001, 0.055], [0.085, 0.0, 0.056]]
