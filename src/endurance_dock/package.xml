<?xml version="1.0"?>
<package format="3">
  <name>endurance_dock</name>
  <version>0.1.0</version>
  <description>
    Vision docking for the ENDURANCE AUV: blinking-light candidate extraction and tracking, spiral
    search, lateral/vertical docking controllers and the docking state machine (ROS-free core),
    plus benchmarks.
  </description>
  <maintainer email="endurance@example.org">ENDURANCE autonomy team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>actionlib</depend>
  <depend>boost</depend>
  <depend>cv_bridge</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>eigen</depend>
  <depend>endurance_common</depend>
  <depend>endurance_msgs</depend>
  <depend>image_transport</depend>
  <depend>libopencv-dev</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>rosbag</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>

  <test_depend>actionlib_msgs</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
