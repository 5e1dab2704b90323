find_package(benchmark REQUIRED)

add_executable(rope_benchmark rope_benchmark.cpp)
target_link_libraries(rope_benchmark PRIVATE liftplan_engine benchmark::benchmark
                      liftplan_options)
