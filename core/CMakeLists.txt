skjump_module(NAME core DEPS Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::XLSXWRITER)
target_compile_definitions(skjump_core PRIVATE SKJUMP_DATA_DIR="${SKJUMP_DATA_DIR}" SKJUMP_VERSION="${PROJECT_VERSION}"
                                               SKJUMP_JS_DIR="${SKJUMP_JS_DIR}")
