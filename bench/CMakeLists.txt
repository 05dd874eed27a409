# Benchmarks (Google Benchmark), apart from the tests.
add_executable(firetrack_bench kinematic_run_benchmark.cpp optimizer_benchmark.cpp study_benchmark.cpp
               rigid_body_benchmark.cpp energy_benchmark.cpp)
# Bullet directly too: rigid_body_benchmark.cpp times a bare Bullet world as the baseline.
target_link_libraries(firetrack_bench PRIVATE io optimizer sensitivity sim exec dynamics core benchmark::benchmark
                      PkgConfig::BULLET)
