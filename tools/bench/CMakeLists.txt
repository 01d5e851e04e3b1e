# Benchmarks (Google Benchmark): build/bin/bench_*; they measure speed, tests never do.

add_executable(bench_navigation bench_navigation.cpp)
target_include_directories(bench_navigation PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_navigation PRIVATE minav_navigation opencv_imgcodecs benchmark::benchmark)
target_compile_definitions(bench_navigation PRIVATE MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
minav_target(bench_navigation)
