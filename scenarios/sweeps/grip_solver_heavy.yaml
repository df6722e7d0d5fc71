# The heavy rows of the local object matrix (local_object_matrix.yaml: the Fig. 8 task, one
# controller file) with the friction-feasibility grip (controller.grip_solver,
# core/control/grip_solver.h), the load take-up it needs (docs/status.md) and the solver's
# floor following the sensed load (controller.load_floor, core/control/local_controller.h):
# 150 g, 200 g and 250 g hold within the matrix's bounds. Without load_floor 200 g slides
# (F, M, R at the 0.6 N floor on the object's true cone: RMS 0.031). Not the default set: on
# the whole matrix it leaves the box and the rounded box out of bounds and the paper's Fig. 8
# cylinder goes from RMS 0.0017 to 0.0062 (/work/helpers/gate_findings.md of stop 21).
# `ctest -R grip_solver_heavy` asserts the rows with the matrix test's thresholds
# (tests/sweep/object_matrix_test.sh).
scenario: ../paper/fig8_object.yaml
name: grip_solver_heavy
set:
  outputs.video: false
  controller.grip_solver: true
  controller.load_floor: 0.5
  controller.stiffness_push: 1
  controller.servo_kp: 2
  controller.max_force: 4.5
  controller.composite.max_force_offset: 0.06
  controller.position.max_resultant: 4
  controller.position.resultant_d: 20
  controller.position.uptake_time: 0.05
  # the translation feedback's noise deadband (core/control/local_controller.h): without it the
  # set follows the 0.5 cm vision noise (p5mm rows 0.0044-0.0093 rad, the paper's noisy sphere
  # 0.0060 > 0.0053); with 2: 0.0031-0.0045 (sphere 0.0035), 0.5 cm + 0.05 rad seeds 1-8
  # 0.021-0.030. Exact vision (these rows): no change
  controller.position.noise_deadband: 2
metrics:
  - orientation.rms_error_rad
  - orientation.final_error_rad
  - max_displacement_after_release_m
  - fingers.worst.grip_force_rms_error_rel
grids:
  - object.mass: [0.15, 0.2, 0.25]
