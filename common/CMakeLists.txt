# rovsim_common: frame math, configuration and thruster geometry. No DDS.
add_library(rovsim_common
  config.cpp
  frames.cpp
  thruster_layout.cpp
)
target_include_directories(rovsim_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rovsim_common PUBLIC Eigen3::Eigen yaml-cpp)
