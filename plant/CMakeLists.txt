# rovsim_plant: the vehicle model and its integrator. No DDS.
add_library(rovsim_plant
  vehicle_model.cpp
  plant_config.cpp
  loop_timeliness.cpp
  plant_simulator.cpp
  plant_checkpoint.cpp
  recorder_gate.cpp
)
target_link_libraries(rovsim_plant PUBLIC rovsim_common)

add_executable(rov_plant main.cpp)
target_link_libraries(rov_plant PRIVATE rovsim_plant rovsim_dds)
