# skjump_module(NAME <name> DEPS <targets...>)
# A module is one folder: every *.cpp except *_test.cpp goes into the library skjump_<name>;
# every *_test.cpp goes into the test executable <name>_tests, run by ctest.
function(skjump_module)
  cmake_parse_arguments(M "" "NAME" "DEPS;TEST_DEPS" ${ARGN})
  file(GLOB lib_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  file(GLOB test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
  list(REMOVE_ITEM lib_sources ${test_sources} "")
  if(lib_sources)
    add_library(skjump_${M_NAME} STATIC ${lib_sources})
    target_include_directories(skjump_${M_NAME} PUBLIC "${PROJECT_SOURCE_DIR}")
    target_link_libraries(skjump_${M_NAME} PUBLIC ${M_DEPS})
  else()  # a module still being written: headers only
    add_library(skjump_${M_NAME} INTERFACE)
    target_include_directories(skjump_${M_NAME} INTERFACE "${PROJECT_SOURCE_DIR}")
    target_link_libraries(skjump_${M_NAME} INTERFACE ${M_DEPS})
  endif()
  if(SKJUMP_BUILD_TESTS AND test_sources)
    add_executable(${M_NAME}_tests ${test_sources})
    target_link_libraries(${M_NAME}_tests PRIVATE skjump_${M_NAME} ${M_TEST_DEPS} GTest::gtest_main GTest::gmock)
    target_compile_definitions(${M_NAME}_tests PRIVATE
      SKJUMP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
      SKJUMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${M_NAME}_tests WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
      PROPERTIES ENVIRONMENT "SKJUMP_DATA=${PROJECT_SOURCE_DIR}/data" DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
