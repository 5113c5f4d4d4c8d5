# rovsim_allocator: least-thrust allocation. No DDS.
add_library(rovsim_allocator
  thruster_allocator.cpp
)
target_link_libraries(rovsim_allocator PUBLIC rovsim_common)
