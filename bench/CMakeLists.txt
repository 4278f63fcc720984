# Benchmarks: each one measures its baseline in the same run.

add_executable(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE skjump_vision benchmark::benchmark)

add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE skjump_kinematics benchmark::benchmark)

add_executable(bench_flight bench_flight.cpp)
target_link_libraries(bench_flight PRIVATE skjump_flight benchmark::benchmark)

add_executable(bench_study bench_study.cpp)
target_link_libraries(bench_study PRIVATE skjump_study benchmark::benchmark)

add_executable(bench_calib bench_calib.cpp)
target_link_libraries(bench_calib PRIVATE skjump_calib skjump_synth benchmark::benchmark)

add_executable(bench_sync bench_sync.cpp)
target_link_libraries(bench_sync PRIVATE skjump_sync benchmark::benchmark)

add_executable(bench_synth bench_synth.cpp)
target_link_libraries(bench_synth PRIVATE skjump_synth benchmark::benchmark)
