# The heavy rows of the local object matrix (local_object_matrix.yaml: the Fig. 8 task, one
# controller file): 150 g, 200 g and 250 g, run in the default suite (three runs, seconds) so
# that a change that drops them fails fast. Since stop 22 the controller file itself
# (scenarios/paper/local_controller.yaml) carries the grip that holds them: the friction-
# feasibility grip (controller.grip_solver, core/control/grip_solver.h), its floor following
# the sensed load (load_floor), the load take-up and the noise deadband; before that this file
# set them on top of the old default (the planner of the paper's G1-G2), which drops all three.
# `ctest -R grip_solver_heavy` asserts the rows with the matrix test's thresholds
# (tests/sweep/object_matrix_test.sh).
scenario: ../paper/fig8_object.yaml
name: grip_solver_heavy
set:
  outputs.video: false
metrics:
  - orientation.rms_error_rad
  - orientation.final_error_rad
  - max_displacement_after_release_m
  - fingers.worst.grip_force_rms_error_rel
grids:
  - object.mass: [0.15, 0.2, 0.25]
