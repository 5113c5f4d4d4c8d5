# rovsim_disturbance: current and external-force model (eq. 23–26), live injection on top of
# it, rov_inject's command parser and the scenario's scheduled events. No DDS.
add_library(rovsim_disturbance
  disturbance_model.cpp
  injection_state.cpp
  inject_command.cpp
  scheduled_commands.cpp
)
target_link_libraries(rovsim_disturbance PUBLIC rovsim_vehicle)

# rov_disturbance as a component, for its own main and for rov_sim, with the conversion between
# the injection topics and the library types that rov_inject shares.
add_library(rovsim_disturbance_node disturbance_node.cpp injection_msg.cpp)
target_link_libraries(rovsim_disturbance_node PUBLIC rovsim_disturbance rovsim_dds)

add_executable(rov_disturbance main.cpp)
target_link_libraries(rov_disturbance PRIVATE rovsim_disturbance_node)

# rov_inject: one live command (disturbance, thruster fault or steering) to a running loop.
add_executable(rov_inject inject_main.cpp)
target_link_libraries(rov_inject PRIVATE rovsim_disturbance_node)
