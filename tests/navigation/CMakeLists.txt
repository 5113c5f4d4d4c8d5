# Unit tests of rovsim_navigation: convergence, NEES consistency, late and missing samples, faults;
# the navigator's answers against arrival order.
add_executable(navigation_tests navigation_filter_test.cpp navigator_test.cpp)
target_link_libraries(navigation_tests PRIVATE rovsim_navigation GTest::gtest_main)
target_compile_definitions(navigation_tests PRIVATE ROVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(navigation_tests)
