add_executable(monitor_tests
  run_metrics_test.cpp
  summary_json_test.cpp
)
target_link_libraries(monitor_tests PRIVATE rovsim_monitor GTest::gtest_main)
gtest_discover_tests(monitor_tests)
