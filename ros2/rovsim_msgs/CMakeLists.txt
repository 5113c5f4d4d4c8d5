# ROS 2 message package of the rovsim topic types (colcon build in a ROS 2 workspace; not part
# of the rovsim build). Every .msg has the CDR layout of its idl/ type: tests/interop/decode
# decodes Fast DDS's serialized samples against these files and checks them against idl/.
cmake_minimum_required(VERSION 3.8)
project(rovsim_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  msg/AhrsSample.msg
  msg/AltimeterSample.msg
  msg/ControllerCommand.msg
  msg/ControllerStatus.msg
  msg/DepthSample.msg
  msg/Disturbance.msg
  msg/DisturbanceActive.msg
  msg/DisturbanceCommand.msg
  msg/DvlSample.msg
  msg/NavState.msg
  msg/RecorderProgress.msg
  msg/SeabedContact.msg
  msg/SensorCommand.msg
  msg/Tether.msg
  msg/ThrusterCommand.msg
  msg/UsblSample.msg
  msg/VehicleState.msg
  msg/WrenchCommand.msg
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
