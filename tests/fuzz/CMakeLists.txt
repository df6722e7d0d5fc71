# The scenario loader under fuzzing (tests/fuzz/scenario_target.h says what is checked).
add_library(inhand_fuzz_target STATIC scenario_target.cc)
target_link_libraries(inhand_fuzz_target PUBLIC inhand_sim)
target_compile_definitions(inhand_fuzz_target PRIVATE INHAND_SOURCE_DIR="${INHAND_SOURCE_DIR}")

# the seeds (the repository's scenarios, the bad-input files) and every input that ever failed,
# on every test run, with any compiler
add_executable(scenario_regress scenario_regress.cc)
target_link_libraries(scenario_regress PRIVATE inhand_fuzz_target)
add_test(NAME fuzz_regressions
  COMMAND scenario_regress ${CMAKE_CURRENT_SOURCE_DIR}/regressions
    ${INHAND_SOURCE_DIR}/scenarios ${INHAND_SOURCE_DIR}/tests/workbench/data)
set_tests_properties(fuzz_regressions PROPERTIES LABELS "workbench;fuzz" TIMEOUT 300)

# libFuzzer itself: the `fuzz` preset (clang from Debian, ASan + UBSan)
if(INHAND_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "INHAND_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  add_executable(scenario_fuzz scenario_fuzz.cc)
  target_link_libraries(scenario_fuzz PRIVATE inhand_fuzz_target)
  target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
  set(_run ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:scenario_fuzz> ${INHAND_SOURCE_DIR})
  add_test(NAME fuzz_scenario_short COMMAND ${_run} 45 1)
  set_tests_properties(fuzz_scenario_short PROPERTIES LABELS fuzz TIMEOUT 300)
  add_test(NAME fuzz_scenario_10min COMMAND ${_run} 600)
  set_tests_properties(fuzz_scenario_10min PROPERTIES LABELS "fuzz;long" TIMEOUT 900)
endif()
