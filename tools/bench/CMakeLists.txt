# Benchmarks (Google Benchmark): build/bin/bench_*; they measure speed, tests never do.
