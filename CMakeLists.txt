cmake_minimum_required(VERSION 3.22)
project(skjump VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Warnings are errors in skjump's own code (every target here is ours; no third-party sources are
# built). OFF only to try a compiler the code has not been checked with.
option(SKJUMP_WERROR "Treat compiler warnings as errors" ON)
if(SKJUMP_WERROR)
  add_compile_options(-Werror)
  # GCC 12's -Wrestrict and -Wmaybe-uninitialized fire inside libstdc++'s own inlined string and
  # variant code (GCC bugs 105329, 105651), not in ours: they stay visible warnings, not errors.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-error=restrict -Wno-error=maybe-uninitialized)
  endif()
endif()

option(SKJUMP_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(SKJUMP_BUILD_BENCH "Build the benchmarks" ON)
# Sanitizers for every target, e.g. -DSKJUMP_SANITIZE=address,undefined (scripts/test.sh runs the
# unit tests so); any report of undefined behaviour stops the program.
set(SKJUMP_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
# libFuzzer targets of the input parsers in tests/fuzz (needs clang; implies coverage instrumentation).
option(SKJUMP_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(SKJUMP_SANITIZE)
  add_compile_options(-fsanitize=${SKJUMP_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SKJUMP_SANITIZE})
endif()
if(SKJUMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKJUMP_FUZZ needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui video calib3d tracking)
find_package(Ceres REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)
pkg_check_modules(XLSXWRITER REQUIRED IMPORTED_TARGET xlsxwriter)
if(SKJUMP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(SKJUMP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Where the executable finds data/ (hills, Winter table, aero tables); SKJUMP_DATA overrides it.
set(SKJUMP_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
# The report's plotting libraries (scripts/install-deps.sh installs them there); SKJUMP_JS overrides it.
set(SKJUMP_JS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/third_party/node_modules")
include(cmake/SkjumpModule.cmake)

add_subdirectory(core)
add_subdirectory(calib)
add_subdirectory(kinematics)
add_subdirectory(flight)
add_subdirectory(sync)
add_subdirectory(vision)
add_subdirectory(synth)
add_subdirectory(study)
add_subdirectory(analysis)
add_subdirectory(apps)
if(SKJUMP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SKJUMP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SKJUMP_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# `cmake --install build --prefix PREFIX`: PREFIX/bin/skjump finds its data and the report's
# plotting libraries in PREFIX/share/skjump (core/data_path.h, docs/install.md), so the
# installed folder can be moved as a whole.
install(TARGETS skjump RUNTIME DESTINATION bin)
install(DIRECTORY data/ DESTINATION share/skjump/data)
foreach(library vega vega-lite vega-embed)
  install(DIRECTORY "${SKJUMP_JS_DIR}/${library}/build/" DESTINATION "share/skjump/js/${library}/build"
          FILES_MATCHING PATTERN "${library}.min.js")
endforeach()
