<?xml version="1.0"?>
<package format="2">
  <name>endurance_mission</name>
  <version>0.1.0</version>
  <description>Vehicle description (URDF), static lake frames, and the low-level vehicle controller
    (velocity setpoints to thrust allocation) of the ENDURANCE AUV, the survey map and the setpoint
    watchdog that keeps every setpoint inside the safety envelope; later the mission executive.</description>
  <maintainer email="endurance-dev@example.org">ENDURANCE developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>diagnostic_updater</depend>
  <depend>endurance_common</depend>
  <depend>endurance_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <!-- the operator panel (library endurance_mission_rviz, an rviz plugin: nothing builds on it) -->
  <build_depend>rviz</build_depend>
  <exec_depend>rviz</exec_depend>
  <build_depend>pluginlib</build_depend>
  <exec_depend>pluginlib</exec_depend>
  <build_depend>qtbase5-dev</build_depend>
  <exec_depend>libqt5-widgets</exec_depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>actionlib</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>endurance_nav</exec_depend>
  <exec_depend>endurance_sonde</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>diagnostic_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
    <rviz plugin="${prefix}/rviz_plugins.xml"/>
  </export>
</package>
