<?xml version="1.0"?>
<package format="2">
  <name>endurance_sonde</name>
  <version>0.1.0</version>
  <description>
    Sonde profiler of the ENDURANCE AUV: spool kinematics with cable layering, jerk-limited
    S-curve winch motion, a sonde height-above-bottom estimator that survives altimeter dropouts,
    the cast state machine with its safety checks, depth binning, and a Monte-Carlo cast bench.
  </description>
  <maintainer email="endurance-dev@example.org">ENDURANCE developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>rosunit</test_depend>
</package>
