skjump_module(NAME vision DEPS skjump_core skjump_calib ${OpenCV_LIBS})
