# Benchmarks (Google Benchmark): build/bin/bench_*; they measure speed, tests never do.

# bench_mi: MI kernels, omega derivatives and registration at 640 x 480 (navigation/mi, registration).
add_executable(bench_mi bench_mi.cpp)
target_include_directories(bench_mi PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_mi PRIVATE MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_mi PRIVATE minav_navigation opencv_imgcodecs benchmark::benchmark)
minav_target(bench_mi)
