include(GoogleTest)
# Under the sanitizers (asan preset), Mesa's llvmpipe driver, which EGL dlopens and eglTerminate
# unloads, leaves small allocations whose stacks point into the unloaded driver: LeakSanitizer
# cannot name the module, so no suppression in tests/sanitizers/lsan.supp can match them. The
# tests whose processes open GL run with leak detection off (ASan and UBSan still check them);
# every other test keeps LeakSanitizer.
option(INHAND_SANITIZE "The build is instrumented with ASan/UBSan (set by the asan preset)" OFF)
set(INHAND_GL_TEST_PROPERTIES)
if(INHAND_SANITIZE)
  set(INHAND_GL_TEST_PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1:detect_stack_use_after_return=1")
endif()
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
