# rovsim_water: the one description of the water's motion that the plant's hydrodynamics, the
# tether's nodes and the disturbance generator ask: the water's properties (water.yaml), linear
# (Airy) waves with the finite-depth dispersion relation, a JONSWAP sea with directional
# spreading, and the current and waves together at a point and time. No DDS.
add_library(rovsim_water
  dispersion.cpp
  jonswap.cpp
  sea_state.cpp
  water_motion.cpp
  water_properties.cpp
  wave_field.cpp
)
target_link_libraries(rovsim_water PUBLIC rovsim_common)
# The component loops of wave_field.cpp vectorise only with these: no errno from the maths
# functions (never read here) and no assumed floating-point traps (none are enabled). Neither
# changes a result: IEEE arithmetic stays as it is (unlike -ffast-math).
target_compile_options(rovsim_water PRIVATE -fno-math-errno -fno-trapping-math)
