# rovsim_monitor: run metrics (DESIGN.md §6) and their summary JSON. No DDS.
add_library(rovsim_monitor
  run_metrics.cpp
  summary_json.cpp
)
target_link_libraries(rovsim_monitor PUBLIC rovsim_common nlohmann_json::nlohmann_json)
target_sources(rovsim_monitor PRIVATE console_view.cpp)

add_executable(rov_monitor main.cpp topic_csv.cpp)
target_link_libraries(rov_monitor PRIVATE rovsim_monitor rovsim_dds)
