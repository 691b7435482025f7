<?xml version="1.0"?>
<package format="2">
  <name>endurance_msgs</name>
  <version>0.1.0</version>
  <description>Messages, services and actions of the ENDURANCE under-ice AUV autonomy stack.</description>
  <maintainer email="endurance-dev@example.org">ENDURANCE developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
