# Unit tests of rovsim_vehicle: the vehicle file, Fossen's model and the thruster layout and dynamics.
add_executable(vehicle_tests
  thrust_curve_test.cpp
  thruster_dynamics_test.cpp
  thruster_layout_test.cpp
  vehicle_file_test.cpp
  vehicle_model_test.cpp
)
target_link_libraries(vehicle_tests PRIVATE rovsim_vehicle GTest::gtest_main)
target_compile_definitions(vehicle_tests PRIVATE ROVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(vehicle_tests)
