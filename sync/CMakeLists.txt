skjump_module(NAME sync DEPS skjump_core skjump_kinematics)
