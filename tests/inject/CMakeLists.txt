# rov_inject's settings (no DDS) and the conversions of a parsed command into its sample.
add_executable(inject_tests inject_settings_test.cpp)
target_link_libraries(inject_tests PRIVATE rovsim_inject GTest::gtest_main)
target_compile_definitions(inject_tests PRIVATE ROVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(inject_tests)

add_executable(inject_msg_tests command_msg_test.cpp)
target_link_libraries(inject_msg_tests PRIVATE rovsim_inject_node GTest::gtest_main)
gtest_discover_tests(inject_msg_tests)
