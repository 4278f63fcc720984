# Benchmarks: each one measures its baseline in the same run.

add_executable(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE skjump_vision skjump_synth benchmark::benchmark)

add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE skjump_kinematics benchmark::benchmark)

add_executable(bench_flight bench_flight.cpp)
target_link_libraries(bench_flight PRIVATE skjump_flight benchmark::benchmark)

add_executable(bench_study bench_study.cpp)
target_link_libraries(bench_study PRIVATE skjump_study benchmark::benchmark)

add_executable(bench_calib bench_calib.cpp)
target_link_libraries(bench_calib PRIVATE skjump_calib skjump_synth benchmark::benchmark)

add_executable(bench_sync bench_sync.cpp)
target_link_libraries(bench_sync PRIVATE skjump_sync benchmark::benchmark)

add_executable(bench_synth bench_synth.cpp)
target_link_libraries(bench_synth PRIVATE skjump_synth benchmark::benchmark)

# The tracking validation harness on randomised scenes (scripts/validate.sh), and its fixed-seed
# CI subset: two small scenes with and without markers, asserting what the tracker achieves.
add_executable(validate_tracking validate_tracking.cpp tracking_validation.cpp)
target_link_libraries(validate_tracking PRIVATE skjump_synth skjump_vision CLI11::CLI11)
if(SKJUMP_BUILD_TESTS)
  # Measured with the tracker of this commit, 640x480 at 120 fps: cluttered seed 1 with disc
  # markers RMS 0.06 px, nothing lost or unflagged over 3 px (issue 15's goals, asserted as such);
  # without markers RMS 0.52 px, nothing lost or unflagged; hard seed 1 (dark suit, flicker,
  # H.264) with markers RMS 0.15 px, nothing lost or unflagged (was 6.91 px, 22 % lost, 17 %
  # unflagged before the first step's motion was voted on by all points): the goals, asserted.
  add_test(NAME validate.ci_cluttered
           COMMAND validate_tracking --scene cluttered --scenes 1 --first-seed 1 --width 640 --height 480 --fps 120
                   --out ${CMAKE_CURRENT_BINARY_DIR}/validate_ci_cluttered --assert-rms-markers 0.3
                   --assert-rms-markerless 1.0 --assert-lost 0.01 --assert-unflagged 0.005)
  add_test(NAME validate.ci_hard
           COMMAND validate_tracking --scene hard --markers on --scenes 1 --first-seed 1 --width 640 --height 480
                   --fps 120 --out ${CMAKE_CURRENT_BINARY_DIR}/validate_ci_hard --assert-rms-markers 0.3
                   --assert-lost 0.01 --assert-unflagged 0.0001)
  set_tests_properties(validate.ci_cluttered validate.ci_hard PROPERTIES
    ENVIRONMENT "SKJUMP_DATA=${PROJECT_SOURCE_DIR}/data" TIMEOUT 300)
endif()
