# Unit tests of rovsim_allocator: least-thrust, direction-keeping thruster allocation.
add_executable(allocator_tests
  thruster_allocator_test.cpp
)
target_link_libraries(allocator_tests PRIVATE rovsim_allocator rovsim_allocation_counter
                      GTest::gtest_main)
gtest_discover_tests(allocator_tests)
