# Integration tests: the real binaries over real Fast DDS on loopback, each test on its own
# DDS domain so that tests never hear each other.
add_library(rovsim_test_processes STATIC process_group.cpp)
target_include_directories(rovsim_test_processes PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rovsim_test_processes PUBLIC
  ROVSIM_BUILD_DIR="${PROJECT_BINARY_DIR}" ROVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(integration_tests
  closed_loop_dds_test.cpp
  bad_input_test.cpp
  lockstep_test.cpp
)
target_link_libraries(integration_tests PRIVATE rovsim_test_processes rovsim_dds
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(integration_tests rov_plant rov_controller rov_allocator rov_disturbance
                 rov_monitor)
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)
