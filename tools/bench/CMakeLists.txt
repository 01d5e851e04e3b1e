# Benchmarks (Google Benchmark): build/bin/bench_*; they measure speed, tests never do.

add_executable(bench_render bench_render.cpp)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_render PRIVATE MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_render PRIVATE minav_engine benchmark::benchmark)
minav_target(bench_render)
