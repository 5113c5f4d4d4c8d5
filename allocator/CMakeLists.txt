# rovsim_allocator: least-thrust allocation. No DDS.
add_library(rovsim_allocator
  thruster_allocator.cpp
)
# The layout (vehicle/thruster_layout.h) comes from rovsim_vehicle.
target_link_libraries(rovsim_allocator PUBLIC rovsim_vehicle rovsim_common)

# rov_allocator as a component, for its own main and for rov_sim.
add_library(rovsim_allocator_node allocator_node.cpp)
target_link_libraries(rovsim_allocator_node PUBLIC rovsim_allocator rovsim_dds)

add_executable(rov_allocator main.cpp)
target_link_libraries(rov_allocator PRIVATE rovsim_allocator_node)

# allocator_benchmark: ns per allocate() (reachable, saturating, out-of-reach, failed thruster;
# paper layout and 16 thrusters).
if(ROVSIM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
endif()
if(benchmark_FOUND)
  add_executable(allocator_benchmark allocator_benchmark.cpp)
  target_link_libraries(allocator_benchmark PRIVATE rovsim_allocator benchmark::benchmark)
endif()
