# End-to-end tests: run the real `skjump` executable on synthetic trials.
file(GLOB e2e_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.sh")
foreach(test_script ${e2e_tests})
  get_filename_component(test_name ${test_script} NAME_WE)
  add_test(NAME e2e.${test_name} COMMAND bash ${test_script} $<TARGET_FILE:skjump>)
  set_tests_properties(e2e.${test_name} PROPERTIES
    ENVIRONMENT "SKJUMP_DATA=${PROJECT_SOURCE_DIR}/data;SKJUMP_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 600)
endforeach()
