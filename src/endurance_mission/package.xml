<?xml version="1.0"?>
<package format="2">
  <name>endurance_mission</name>
  <version>0.1.0</version>
  <description>Vehicle description (URDF), static lake frames, and the low-level vehicle controller
    (velocity setpoints to thrust allocation) of the ENDURANCE AUV; later the mission executive.</description>
  <maintainer email="endurance-dev@example.org">ENDURANCE developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>endurance_common</depend>
  <depend>endurance_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>actionlib</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <test_depend>diagnostic_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
