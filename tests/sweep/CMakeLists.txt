# `inhand sweep`: the command line, resuming after Ctrl-C, the report in a browser, a real
# single-node Slurm, and the pool's throughput
set(sweep_args $<TARGET_FILE:inhand> ${INHAND_SOURCE_DIR})
add_test(NAME sweep_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh ${sweep_args})
add_test(NAME sweep_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_resume_test.sh ${sweep_args})
add_test(NAME sweep_files COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_files_test.sh ${sweep_args})
set_tests_properties(sweep_cli sweep_resume sweep_files PROPERTIES LABELS "cli;sweep" TIMEOUT 300)

add_test(NAME sweep_report
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh ${sweep_args}
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_report.png)
set_tests_properties(sweep_report PROPERTIES LABELS "report;sweep" TIMEOUT 300
  SKIP_RETURN_CODE 77 ${INHAND_GL_TEST_PROPERTIES})

add_test(NAME sweep_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${sweep_args})
set_tests_properties(sweep_slurm PROPERTIES LABELS "slurm;sweep" TIMEOUT 600
  SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# the acceptance figure: -j 2 at least 1.8 times the throughput of -j 1 (minutes; label long)
add_test(NAME sweep_bench
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_sweep.sh ${sweep_args} --min-ratio 1.8)
set_tests_properties(sweep_bench PROPERTIES LABELS "long;bench;sweep" TIMEOUT 1800
  RUN_SERIAL TRUE)

# the object matrix of issue 9, every row asserted (a few minutes; label long)
add_test(NAME object_matrix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/object_matrix_test.sh ${sweep_args})
set_tests_properties(object_matrix PROPERTIES LABELS "long;sweep" TIMEOUT 1800 RUN_SERIAL TRUE)

# the heavy rows (150, 200, 250 g) with the grip solver, its take-up set and the load floor hold
# within the object matrix's bounds (scenarios/sweeps/grip_solver_heavy.yaml; three runs, seconds)
add_test(NAME grip_solver_heavy
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/object_matrix_test.sh ${sweep_args})
set_tests_properties(grip_solver_heavy PROPERTIES LABELS "sweep" TIMEOUT 300
  ENVIRONMENT OBJECT_MATRIX=grip_solver_heavy)

# the local controller about palm y, z and the diagonal on nine objects (beyond issue 9's x-only
# matrix; label long): every sphere, ellipsoid and capsule row in the matrix's noise-free bounds;
# the boxes' rows are out today (the fingers' distal links lie ~2 mm over a flat top: any turn
# lifts it into them; docs/robustness.md) and are listed, not asserted
add_test(NAME local_axis_matrix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/object_matrix_test.sh ${sweep_args})
set_tests_properties(local_axis_matrix PROPERTIES LABELS "long;sweep" TIMEOUT 1800 RUN_SERIAL TRUE
  ENVIRONMENT "OBJECT_MATRIX=local_axis_matrix;KNOWN_OUT=_shape-(rounded_box|box_small)$")

# the object matrix under 0.5 mm of tactile point noise (label long; the sensor states its
# accuracy, the controller weights the contact normal and point by it and plans the grip for
# it: normal_rate, point_filter, moment_band, grip_stick): every row in the matrix's bounds at
# the scenario's seed 1 (seed 2 too; seed 3 leaves the sharp box out: docs/status.md, stop 27)
add_test(NAME local_tactile_noise_matrix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/object_matrix_test.sh ${sweep_args}
          --set noise.tactile.point_sigma=0.0005)
set_tests_properties(local_tactile_noise_matrix PROPERTIES LABELS "long;sweep" TIMEOUT 1800
  RUN_SERIAL TRUE)

# the sharp box's neighbours (scenarios/sweeps/local_box_matrix.yaml, 13 runs, ~30 s; beyond
# issue 9's matrix): each side 2 mm off, the mass, the hold 1 mm off; the five rows out today
# (docs/robustness.md) are listed, the eight in are asserted
add_test(NAME local_box_matrix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/object_matrix_test.sh ${sweep_args})
set_tests_properties(local_box_matrix PROPERTIES LABELS "long;sweep" TIMEOUT 1800 RUN_SERIAL TRUE
  ENVIRONMENT "OBJECT_MATRIX=local_box_matrix;KNOWN_OUT=^(size-48x52x46|size-48x50x4[48]|mass-0.02|held-y\\+1mm)$")

# the boxes held with the link reaction and the link lean (scenarios/sweeps/
# link_reaction_boxes.yaml; three runs, seconds): F's distal link touches the rounded boxes at
# the rotation's peak; F's and R's last links lean over the sharp box's top edges at the grasp
add_test(NAME link_reaction_boxes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/object_matrix_test.sh ${sweep_args})
set_tests_properties(link_reaction_boxes PROPERTIES LABELS "sweep" TIMEOUT 300
  ENVIRONMENT OBJECT_MATRIX=link_reaction_boxes)

# the gait object matrix of issue 10, every row asserted (a few minutes; label long)
add_test(NAME gait_object_matrix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gait_object_matrix_test.sh ${sweep_args})
set_tests_properties(gait_object_matrix PROPERTIES LABELS "long;sweep" TIMEOUT 1800
  RUN_SERIAL TRUE)
