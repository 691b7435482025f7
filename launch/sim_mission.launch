<launch>
  <!-- The default simulated profiling mission (`make run`): the simulated lake and its instruments
       (launch/sim.launch: emulators speaking the real protocols to the vehicle's drivers, the
       navigation filter, the controller behind the setpoint watchdog, the profiler, docking) and
       the mission executive flying config/missions/default.yaml from the melt hole to the melt hole.
       The vehicle starts floating in the hole, as it is lowered in on the vehicle. -->
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="mission_overview"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="mission_file" default="$(dirname)/../config/missions/default.yaml"/>
  <arg name="auto_start" default="true"/>
  <arg name="sensors_file" default="$(dirname)/../config/sim_sensors.yaml"/>
  <arg name="checkpoint_file" default="/tmp/$(anon endurance_nav_mission).ckpt"/>
  <include file="$(dirname)/sim.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(arg rviz_config)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="sensors_file" value="$(arg sensors_file)"/>
    <arg name="initial_position" value="[0.0, 0.0, -1.0]"/>
    <arg name="checkpoint_file" value="$(arg checkpoint_file)"/>
  </include>
  <!-- In the hole, base_link 1 m below the water line (the hull's top just under it). -->
  <rosparam ns="lake_sim" param="initial_pose">{x: 0.0, y: 0.0, z: -1.0, yaw: 0.0}</rosparam>
  <include file="$(dirname)/mission.launch">
    <arg name="mission_file" value="$(arg mission_file)"/>
    <arg name="auto_start" value="$(arg auto_start)"/>
  </include>
</launch>
