# rovsim_tether: a lumped-mass tether from a top point (fixed, or a boat's path) to the vehicle,
# integrated with the vehicle in the plant's RK4 step (issue 30). No DDS.
add_library(rovsim_tether
  tether_model.cpp
  tether_params.cpp
)
target_link_libraries(rovsim_tether PUBLIC rovsim_water rovsim_seabed)
# The node loops of tether_model.cpp vectorise only with these: sqrt without errno (never read
# here) and no assumed floating-point traps (none are enabled). Neither changes a result: both
# leave IEEE arithmetic as it is (unlike -ffast-math).
target_compile_options(rovsim_tether PRIVATE -fno-math-errno -fno-trapping-math)
