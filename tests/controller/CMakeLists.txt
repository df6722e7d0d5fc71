# controller tests (ctest label "controller"): hand model, planners, laws, IK, primitives,
# task description, regrasp FSM. Build in the controller-only configuration (no MuJoCo).
add_executable(controller_test
  hand_model_test.cc planners_test.cc estimator_test.cc moment_balance_test.cc grip_solver_test.cc ik_test.cc
  servo_force_test.cc resultant_reach_test.cc finger_bound_test.cc contact_slip_test.cc
  composite_test.cc primitives_test.cc task_test.cc)
target_link_libraries(controller_test PRIVATE inhand_core GTest::gtest_main)
gtest_discover_tests(controller_test PROPERTIES LABELS controller)

# the trace's column table (and COLUMNS.md against it) and the ground-truth evaluator: above
# the controller library (inhand_trace), still without MuJoCo
add_executable(trace_eval_test columns_test.cc metrics_test.cc)
target_link_libraries(trace_eval_test PRIVATE inhand_trace GTest::gtest_main)
target_compile_definitions(trace_eval_test PRIVATE INHAND_SOURCE_DIR="${INHAND_SOURCE_DIR}")
gtest_discover_tests(trace_eval_test PROPERTIES LABELS controller)

# the YAML side of the task description (needs yaml-cpp, so not in controller-only)
if(TARGET inhand_scenario)
  add_executable(controller_yaml_test controller_yaml_test.cc)
  target_link_libraries(controller_yaml_test PRIVATE inhand_scenario GTest::gtest_main)
  gtest_discover_tests(controller_yaml_test PROPERTIES LABELS controller)
endif()

# bench_controller: one ManipulationController / local controller tick (not a ctest test)
if(INHAND_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_controller bench_controller.cc)
    target_link_libraries(bench_controller PRIVATE inhand_core benchmark::benchmark)
  endif()
endif()
