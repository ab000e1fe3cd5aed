# Benchmarks: measured by scripts and reported in README.md, never timed in tests.
add_executable(bench_lines bench_lines.cpp)
target_link_libraries(bench_lines PRIVATE lab::math benchmark::benchmark)
