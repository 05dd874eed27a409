# Benchmarks (Google Benchmark), apart from the tests.
add_executable(firetrack_bench kinematic_run_benchmark.cpp optimizer_benchmark.cpp)
target_link_libraries(firetrack_bench PRIVATE io optimizer sim core benchmark::benchmark)
