<launch>
  <!-- The default simulated profiling mission (`make run`): the simulated lake and its instruments
       (launch/sim.launch: emulators speaking the real protocols to the vehicle's drivers, the
       navigation filter, the controller behind the setpoint watchdog, the profiler, docking) and
       the mission executive flying config/missions/default.yaml from the melt hole to the melt hole.
       The vehicle starts where the field team releases it: lowered through the melt hole below the
       ice, on the hole's axis, at 8 m (it floats up at ~0.1 m/s while the stack starts; the Dock
       DESCEND then centres on the light and sinks to the transit depth). Measured: released at the
       surface of the hole (0.8-0.9 m), the light detector does not acquire the lamp 1.3 m above
       the camera and the DESCEND aborts "light lost" after 3 s. -->
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="mission_overview"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="pace_odom_lag" default="0" doc="[s, sim time] the lake's lead on nav/odom (sim.launch; 0: not paced)"/>
  <arg name="pace_camera_lag" default="0" doc="[s, sim time] the lake's lead on the upward camera (sim.launch; 0: not paced)"/>
  <!-- The sound speed profile the map re-ranges returns through: on the vehicle the deployment's
       CTD cast; here the simulated lake's water column stands in for one (a sonde's T and S
       errors, ~0.01 degC and ~0.01 PSU, move the sound speed by < 0.1 m/s). -->
  <arg name="sound_speed_profile" default="$(dirname)/../config/lake/west_lake_bonney_water.csv"/>
  <arg name="mission_file" default="$(dirname)/../config/missions/default.yaml"/>
  <arg name="auto_start" default="true"/>
  <arg name="sensors_file" default="$(dirname)/../config/sim_sensors.yaml"/>
  <arg name="checkpoint_file" default="/tmp/$(anon endurance_nav_mission).ckpt"/>
  <arg name="mapping" default="true" doc="the sonar map (launch/mapping.launch) over the mission"/>
  <arg name="map_dir" default="/tmp/endurance_mapping" doc="where the map's products are saved"/>
  <include file="$(dirname)/sim.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(arg rviz_config)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="pace_odom_lag" value="$(arg pace_odom_lag)"/>
    <arg name="pace_camera_lag" value="$(arg pace_camera_lag)"/>
    <arg name="sensors_file" value="$(arg sensors_file)"/>
    <arg name="initial_position" value="[0.0, 0.0, -8.0]"/>
    <arg name="checkpoint_file" value="$(arg checkpoint_file)"/>
    <arg name="ice_pick_monitor" value="false"/>
  </include>

  <rosparam ns="lake_sim" param="initial_pose">{x: 0.0, y: 0.0, z: -8.0, yaw: 0.0}</rosparam>
  <!-- The profiler's spooler_timeout (0.5 s, five missed polls) is a budget of wall-clock latency
       through driver, socket and drive: at 3 x real time a cast failed "spooler state invalid" and
       the winch then stalled (measured). Above real time it is scaled as in profiler_e2e.test. -->
  <param if="$(eval float(real_time_factor) != 1.0)" name="profiler/spooler_timeout" value="1.0"/>
  <include file="$(dirname)/mission.launch">
    <arg name="mission_file" value="$(arg mission_file)"/>
    <arg name="auto_start" value="$(arg auto_start)"/>
  </include>
  <!-- The Ping360 maps the bottom under every leg: the run brings back a bathymetry and a .bt. -->
  <include if="$(arg mapping)" file="$(dirname)/mapping.launch">
    <arg name="output_dir" value="$(arg map_dir)"/>
    <arg name="sound_speed_profile" value="$(arg sound_speed_profile)"/>
  </include>
</launch>
