<?xml version="1.0"?>
<package format="2">
  <name>endurance_sonde</name>
  <version>0.1.0</version>
  <description>
    Sonde profiler of the ENDURANCE AUV: spool kinematics with cable layering, jerk-limited
    S-curve winch motion, a sonde height-above-bottom estimator that survives altimeter dropouts,
    the cast state machine with its safety checks, depth binning, the Profile action server with
    a manual-mode service, and the profile exporter (CSV + CF NetCDF).
  </description>
  <maintainer email="endurance-dev@example.org">ENDURANCE developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>actionlib</depend>
  <depend>diagnostic_updater</depend>
  <depend>endurance_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>endurance_common</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>python3-netcdf4</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>actionlib_msgs</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
