# command-line tests: shell scripts that drive the built binary as a user would
add_test(NAME cli_run_lifecycle
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_lifecycle_test.sh $<TARGET_FILE:inhand> ${INHAND_SOURCE_DIR})
set_tests_properties(cli_run_lifecycle PROPERTIES LABELS cli TIMEOUT 300 ${INHAND_GL_TEST_PROPERTIES})
# a full disk (small tmpfs folders; root only, skipped with the reason elsewhere)
add_test(NAME cli_disk_full
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_test.sh $<TARGET_FILE:inhand> ${INHAND_SOURCE_DIR})
set_tests_properties(cli_disk_full PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77
                     ${INHAND_GL_TEST_PROPERTIES})
