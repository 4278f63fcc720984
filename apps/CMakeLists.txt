file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB app_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
list(REMOVE_ITEM app_sources ${app_tests} "")
add_executable(skjump ${app_sources})
target_include_directories(skjump PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(skjump PRIVATE skjump_core skjump_calib skjump_vision skjump_kinematics skjump_sync
                      skjump_flight skjump_synth skjump_study skjump_analysis CLI11::CLI11 SQLite::SQLite3 PkgConfig::XLSXWRITER)
