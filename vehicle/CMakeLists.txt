# rovsim_vehicle: a vehicle from its YAML file — Fossen's model (M, C, D, g) and the thruster
# layout and what each thruster delivers — shared by the plant, the controller's nominal model and the allocator. No DDS.
add_library(rovsim_vehicle
  thrust_curve.cpp
  thruster_dynamics.cpp
  thruster_layout.cpp
  vehicle_file.cpp
  vehicle_model.cpp
)
target_link_libraries(rovsim_vehicle PUBLIC rovsim_common)
