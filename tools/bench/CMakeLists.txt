# Benchmarks (Google Benchmark): build/bin/bench_*; they measure speed, tests never do.

# bench_physics: simulated seconds per wall second of the Pioneer 3-DX (engine/physics/).
add_executable(bench_physics bench_physics.cpp)
target_include_directories(bench_physics PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_physics PRIVATE minav_engine benchmark::benchmark)
minav_target(bench_physics)
