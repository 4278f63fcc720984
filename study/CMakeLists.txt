skjump_module(NAME study DEPS skjump_core SQLite::SQLite3 PkgConfig::XLSXWRITER Boost::headers)
