# Benchmarks (Google Benchmark), apart from the tests.
add_executable(firetrack_bench kinematic_run_benchmark.cpp)
target_link_libraries(firetrack_bench PRIVATE io sim core benchmark::benchmark)
