skjump_module(NAME kinematics DEPS skjump_core skjump_calib)
