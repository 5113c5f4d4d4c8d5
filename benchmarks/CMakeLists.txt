# Google Benchmark timings of the per-step work of each library (not tests: they print figures).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(step_benchmark step_benchmark.cpp)
  target_link_libraries(step_benchmark PRIVATE rovsim_plant rovsim_controller rovsim_disturbance
                        benchmark::benchmark)
  target_compile_definitions(step_benchmark PRIVATE ROVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# dds_ring_benchmark: the bare three-process ring of the loop's types and QoS (scripts/benchmark).
add_executable(dds_ring_benchmark dds_ring_benchmark.cpp)
target_link_libraries(dds_ring_benchmark PRIVATE rovsim_dds)
