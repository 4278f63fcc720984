skjump_module(NAME synth DEPS skjump_core skjump_calib skjump_vision skjump_kinematics skjump_flight ${OpenCV_LIBS} PkgConfig::APRILTAG)
