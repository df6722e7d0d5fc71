include(GoogleTest)
if(INHAND_FUZZ)  # the fuzz build (clang, sanitizers): the fuzzer and its runs only
  add_subdirectory(fuzz)
  return()
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/controller/CMakeLists.txt AND NOT INHAND_SKIP_CONTROLLER_TESTS)
  add_subdirectory(controller)
endif()
if(NOT INHAND_CONTROLLER_ONLY)
  add_subdirectory(render)
  add_subdirectory(workbench)
  add_subdirectory(fuzz)
  add_subdirectory(sweep)
  add_subdirectory(cli)
endif()

# the include boundaries of ARCHITECTURE.md as a test (runs in the controller-only preset too)
add_test(NAME include_boundaries
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_boundaries.sh ${CMAKE_SOURCE_DIR})
add_test(NAME include_boundaries_self_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_boundaries.sh ${CMAKE_SOURCE_DIR} --self-test)
set_tests_properties(include_boundaries include_boundaries_self_test PROPERTIES LABELS controller)
