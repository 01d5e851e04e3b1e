# Benchmarks (Google Benchmark): build/bin/bench_*; they measure speed, tests never do.

# bench_physics: simulated seconds per wall second of the Pioneer 3-DX (engine/physics/).
add_executable(bench_physics bench_physics.cpp)
target_include_directories(bench_physics PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_physics PRIVATE minav_engine benchmark::benchmark)
minav_target(bench_physics)
add_executable(bench_navigation bench_navigation.cpp)
target_include_directories(bench_navigation PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_navigation PRIVATE minav_navigation opencv_imgcodecs benchmark::benchmark)
target_compile_definitions(bench_navigation PRIVATE MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
minav_target(bench_navigation)
