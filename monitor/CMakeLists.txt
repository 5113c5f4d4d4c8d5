# rovsim_monitor: run metrics (DESIGN.md §6). No DDS.
add_library(rovsim_monitor
  run_metrics.cpp
)
target_link_libraries(rovsim_monitor PUBLIC rovsim_common)
