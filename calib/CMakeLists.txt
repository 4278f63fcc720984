skjump_module(NAME calib DEPS skjump_core ${OpenCV_LIBS} Ceres::ceres PkgConfig::APRILTAG)
