# workbench tests: the simulation, scenarios, the run loop, the CLI
add_executable(workbench_tests
  agreement_test.cc scenario_test.cc sim_test.cc trace_test.cc run_test.cc gait_test.cc
  fig8_test.cc contact_slide_test.cc mujoco_guard.cc)
target_link_libraries(workbench_tests PRIVATE inhand_workbench GTest::gtest_main)
target_compile_definitions(workbench_tests PRIVATE
  INHAND_SOURCE_DIR="${INHAND_SOURCE_DIR}"
  INHAND_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  INHAND_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
gtest_discover_tests(workbench_tests PROPERTIES LABELS workbench
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)

# the long matrices (label `long`, left out of the default preset: ctest --preset long)
add_executable(workbench_long_tests gait_matrix_test.cc mujoco_guard.cc)
target_link_libraries(workbench_long_tests PRIVATE inhand_workbench GTest::gtest_main)
target_compile_definitions(workbench_long_tests PRIVATE
  INHAND_SOURCE_DIR="${INHAND_SOURCE_DIR}"
  INHAND_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  INHAND_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
gtest_discover_tests(workbench_long_tests PROPERTIES LABELS long TIMEOUT 600
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)

# the command line as a user types it
add_test(NAME cli_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke_test.sh $<TARGET_FILE:inhand> ${INHAND_SOURCE_DIR})
set_tests_properties(cli_smoke PROPERTIES LABELS "workbench;cli" TIMEOUT 300
                     ${INHAND_GL_TEST_PROPERTIES})

if(INHAND_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_workbench bench_workbench.cc)
  target_link_libraries(bench_workbench PRIVATE inhand_workbench benchmark::benchmark)
  target_compile_definitions(bench_workbench PRIVATE INHAND_SOURCE_DIR="${INHAND_SOURCE_DIR}")
endif()

# bad input through the command line: exit 2, located message, nothing written anywhere
add_test(NAME cli_bad_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh $<TARGET_FILE:inhand> ${INHAND_SOURCE_DIR})
set_tests_properties(cli_bad_input PROPERTIES LABELS "workbench;cli" TIMEOUT 300)
