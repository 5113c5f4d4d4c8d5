# rovsim_disturbance: current and external-force model (eq. 23–26), live injection on top of
# it, the loop's command language (rov_inject's, inject/) and the scenario's scheduled events.
# No DDS.
add_library(rovsim_disturbance
  disturbance_model.cpp
  injection_state.cpp
  inject_command.cpp
  scheduled_commands.cpp
)
target_link_libraries(rovsim_disturbance PUBLIC rovsim_vehicle)

# rov_disturbance as a component, for its own main and for rov_sim, with the conversion between
# the injection topics and the library types that rov_inject and rov_foxglove share.
add_library(rovsim_disturbance_node disturbance_node.cpp injection_msg.cpp)
target_link_libraries(rovsim_disturbance_node PUBLIC rovsim_disturbance rovsim_dds)

add_executable(rov_disturbance main.cpp)
target_link_libraries(rov_disturbance PRIVATE rovsim_disturbance_node)

