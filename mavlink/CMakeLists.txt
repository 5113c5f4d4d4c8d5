# rovsim_mavlink: the MAVLink 2 codec (messages, framing, CRC) written from the specification,
# since Debian packages no MAVLink library. No DDS, no sockets.
add_library(rovsim_mavlink
  crc.cpp
  frame.cpp
  messages.cpp
)
target_include_directories(rovsim_mavlink PUBLIC ${PROJECT_SOURCE_DIR})

# The vehicle's side of the link: streams, telemetry, commands, the UDP socket, the YAML. No DDS.
add_library(rovsim_mavlink_vehicle
  ardusub.cpp
  joystick_buttons.cpp
  mavlink_config.cpp
  mavlink_vehicle.cpp
  parameters.cpp
  pilot_link.cpp
  streams.cpp
  telemetry.cpp
  udp_link.cpp
)
target_link_libraries(rovsim_mavlink_vehicle PUBLIC rovsim_mavlink rovsim_command rovsim_common)

# rov_mavlink: the DDS side (mavlink/mavlink_node.h).
add_library(rovsim_mavlink_node mavlink_node.cpp)
target_link_libraries(rovsim_mavlink_node PUBLIC rovsim_mavlink_vehicle rovsim_vehicle rovsim_command_msg rovsim_dds)

add_executable(rov_mavlink main.cpp)
target_link_libraries(rov_mavlink PRIVATE rovsim_mavlink_node)
