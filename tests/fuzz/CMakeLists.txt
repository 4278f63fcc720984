# libFuzzer targets of the input parsers (README.md here). Built with -DSKJUMP_FUZZ=ON and clang.
set(fuzz_targets
  "fuzz_csv skjump_core"
  "fuzz_trial_json skjump_core"
  "fuzz_athlete_json skjump_core"
  "fuzz_calib_json skjump_calib"
  "fuzz_control_points skjump_calib"
  "fuzz_deeplabcut skjump_vision"
  "fuzz_camera_headers skjump_vision"
  "fuzz_force_csv skjump_sync"
  "fuzz_landmark_csv skjump_core")
foreach(entry ${fuzz_targets})
  separate_arguments(parts UNIX_COMMAND "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 library)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
