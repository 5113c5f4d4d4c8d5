# rovsim_disturbance: current and external-force model (eq. 23–26). No DDS.
add_library(rovsim_disturbance
  disturbance_model.cpp
)
target_link_libraries(rovsim_disturbance PUBLIC rovsim_common)

add_executable(rov_disturbance main.cpp)
target_link_libraries(rov_disturbance PRIVATE rovsim_disturbance rovsim_dds)
