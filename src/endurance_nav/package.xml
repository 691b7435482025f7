<?xml version="1.0"?>
<package format="3">
  <name>endurance_nav</name>
  <version>0.1.0</version>
  <description>
    ENDURANCE AUV navigation: AHRS + DVL dead reckoning in a linear Kalman filter, depth from two
    cross-checked pressure sensors through a water-density model, gated USBL aiding robust to
    multipath, checkpoint/resume, offline re-navigation from bags.
  </description>
  <maintainer email="endurance@example.org">ENDURANCE team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <!-- Geometry and math (header-only) in the core, program_options in nav_replay. -->
  <depend>boost</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>endurance_common</depend>
  <depend>endurance_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>rosbag</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
