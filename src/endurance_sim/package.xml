<?xml version="1.0"?>
<package format="3">
  <name>endurance_sim</name>
  <version>0.1.0</version>
  <description>
    Simulated West-Lake-Bonney-like lake for the ENDURANCE AUV: a ROS-free core (lake world with
    bathymetry, ice cover, melt hole, glacier face and water column; 6-DOF hovering-vehicle
    dynamics with thrusters and contacts) and the lake_sim node that owns /clock and publishes
    ground truth, contacts and world markers.
  </description>
  <maintainer email="endurance@example.org">ENDURANCE team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>eigen</build_depend>
  <build_export_depend>eigen</build_export_depend>
  <depend>boost</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>
  <depend>roscpp</depend>
  <depend>endurance_common</depend>
  <depend>endurance_driver</depend>
  <depend>endurance_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_ros</depend>
  <depend>topic_tools</depend>
  <depend>visualization_msgs</depend>

  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
