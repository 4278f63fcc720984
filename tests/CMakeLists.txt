# End-to-end tests: run the real `skjump` executable on synthetic trials.
# Tests named in known_failing.txt are still registered but DISABLED (ctest lists them as
# "Not Run (Disabled)"): each line there says why; fixing them is open work, not done work.
file(GLOB e2e_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.sh")
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/known_failing.txt" known_failing REGEX "^[a-z_]+_test")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/known_failing.txt")
foreach(test_script ${e2e_tests})
  get_filename_component(test_name ${test_script} NAME_WE)
  add_test(NAME e2e.${test_name} COMMAND bash ${test_script} $<TARGET_FILE:skjump>)
  set_tests_properties(e2e.${test_name} PROPERTIES
    ENVIRONMENT "SKJUMP_DATA=${PROJECT_SOURCE_DIR}/data;SKJUMP_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 900)
  foreach(entry ${known_failing})
    if(entry MATCHES "^${test_name}[ :]")
      set_tests_properties(e2e.${test_name} PROPERTIES DISABLED TRUE)
    endif()
  endforeach()
endforeach()
