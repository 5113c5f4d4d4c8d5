# Unit tests of rovsim_plant: the Fossen vehicle model and the RK4 plant simulator.
add_executable(plant_tests
  loop_timeliness_test.cpp
  plant_checkpoint_test.cpp
  plant_simulator_test.cpp
  recorder_gate_test.cpp
  vehicle_model_test.cpp
)
target_link_libraries(plant_tests PRIVATE rovsim_plant rovsim_allocation_counter GTest::gtest_main)
gtest_discover_tests(plant_tests)
