<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rovsim_msgs</name>
  <version>0.1.0</version>
  <description>
    The rovsim topic types as ROS 2 messages, with the CDR layout of the project's idl/, so that
    ROS 2 tools (ros2 topic echo) can decode the loop's samples.
  </description>
  <maintainer email="rovsim@example.invalid">rovsim</maintainer>
  <license>TODO: License declaration</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
