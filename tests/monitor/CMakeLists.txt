add_executable(monitor_tests
  console_view_test.cpp
  discovery_graph_test.cpp
  latency_histogram_test.cpp
  loop_timing_test.cpp
  navigation_error_test.cpp
  record_continuity_test.cpp
  record_progress_test.cpp
  run_metrics_test.cpp
  sample_queue_test.cpp
  sample_text_test.cpp
  settle_tracker_test.cpp
  summary_json_test.cpp
  topic_activity_test.cpp
  vehicle_roster_test.cpp
)
target_link_libraries(monitor_tests PRIVATE rovsim_monitor GTest::gtest_main)
gtest_discover_tests(monitor_tests)

# The node's DDS side (the echo table and the text of the generated types), without processes.
add_executable(monitor_node_tests topic_echo_test.cpp)
target_link_libraries(monitor_node_tests PRIVATE rovsim_monitor_node GTest::gtest_main)
gtest_discover_tests(monitor_node_tests)
