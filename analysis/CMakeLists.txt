skjump_module(NAME analysis DEPS skjump_core skjump_calib skjump_vision skjump_kinematics skjump_sync skjump_flight)
target_compile_definitions(skjump_analysis PRIVATE SKJUMP_JS_DIR="${SKJUMP_JS_DIR}")
