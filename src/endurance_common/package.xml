<?xml version="1.0"?>
<package format="2">
  <name>endurance_common</name>
  <version>0.1.0</version>
  <description>Header-only utilities shared by the ENDURANCE packages: the one parameter reader
    (values with their unit and allowed range, errors naming the field, warnings about keys
    nobody read) with its ROS-free core and a thin adaptor for the ROS parameter server.</description>
  <maintainer email="endurance-dev@example.org">ENDURANCE developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- Only ros_params.h uses these; params.h is ROS-free. -->
  <depend>roscpp</depend>
  <depend>diagnostic_msgs</depend>
  <!-- Only yaml_params.h uses it. -->
  <depend>yaml-cpp</depend>
  <!-- Only command_line.h uses it (Boost.ProgramOptions). -->
  <depend>boost</depend>
  <test_depend>rosunit</test_depend>
</package>
