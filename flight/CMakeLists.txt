skjump_module(NAME flight DEPS skjump_core)
