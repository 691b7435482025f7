<launch>
  <!-- The default simulated mission: the West-Lake-Bonney-like lake and the vehicle's dynamics; the
       simulated instruments speak their real protocols to the vehicle's own drivers, whose
       measurements feed the navigation filter, whose odometry closes the controller's loop.
       `make run` starts this; `make run RVIZ=1` adds rviz.
       drivers:=false runs the controller on the simulator's ground truth instead (no instruments). -->
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="drivers" default="true" doc="emulators + drivers + navigation filter in the loop"/>
  <arg name="docking" default="true" doc="simulated upward camera, light detector, Dock action server"/>
  <arg name="rviz_config" default="overview" doc="overview, melt_hole_approach or profiling"/>
  <arg name="pace_odom_lag" default="0" doc="[s, sim time] the lake's lead on nav/odom (0: not paced)"/>
  <arg name="pace_camera_lag" default="0" doc="[s, sim time] the lake's lead on the upward camera's frames (0: not paced; 0.15 = its period 0.1 s + 0.05)"/>
  <arg name="world_file" default="$(dirname)/../config/lake/west_lake_bonney.yaml"/>
  <arg name="sim_file" default="$(dirname)/../config/sim.yaml"/>
  <arg name="sensors_file" default="$(dirname)/../config/sim_sensors.yaml"/>
  <arg name="envelope_file" default="$(dirname)/../config/mission_envelope.yaml"
       doc="the safety envelope the setpoint watchdog enforces"/>
  <!-- The filter starts where config/sim.yaml puts the vehicle (on the vehicle: where it is lowered
       through the melt hole). -->
  <arg name="initial_position" default="[5.0, 0.0, -5.0]"/>
  <!-- One checkpoint file per launch: a restarted filter resumes within this run, a new run starts
       at the deployment point. -->
  <arg name="checkpoint_file" default="/tmp/$(anon endurance_nav_sim).ckpt"/>
  <arg name="sonar" default="true" doc="the mapping sonar's driver (its emulator always serves)"/>
  <arg name="ice_pick_monitor" default="true"
       doc="an ice-pick detector always on, for casts commanded without the executive (false when
            mission.launch runs its own, started by the executive)"/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="endurance_sim" type="lake_sim" name="lake_sim" required="true" output="screen">
    <param name="world_file" value="$(arg world_file)"/>
    <param name="vehicle_file" value="$(dirname)/../config/vehicle.yaml"/>
    <rosparam command="load" file="$(arg sim_file)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <!-- Bounded lag (LagPacer, off by default): with pace_camera_lag > 0 the lake does not run
         ahead of the upward camera's frames by more than that much sim time, with
         pace_odom_lag > 0 not ahead of the navigation filter's odometry. Measured on the 2-core
         machine: camera pacing at 0.25 s holds the lake to 4.4-5.0 x with no frame skipped (the
         renderer takes ~37 ms a frame beside the rest of the stack); odometry pacing at 0.1 s
         stalled the lake at 10 x (docs/RESULTS.md). -->
    <rosparam if="$(eval drivers and docking and float(pace_odom_lag) > 0 and float(pace_camera_lag) > 0)" subst_value="true">
      pace: {topics: [nav/odom, camera_up/camera_info], max_lag: [$(arg pace_odom_lag), $(arg pace_camera_lag)]}
    </rosparam>
    <rosparam if="$(eval drivers and float(pace_odom_lag) > 0 and not (docking and float(pace_camera_lag) > 0))" subst_value="true">
      pace: {topics: [nav/odom], max_lag: [$(arg pace_odom_lag)]}
    </rosparam>
    <rosparam if="$(eval docking and float(pace_camera_lag) > 0 and not (drivers and float(pace_odom_lag) > 0))" subst_value="true">
      pace: {topics: [camera_up/camera_info], max_lag: [$(arg pace_camera_lag)]}
    </rosparam>
    <!-- With the filter in the loop it owns map->odom->base_link; without, the simulator does. -->
    <param name="publish_tf" value="$(eval not drivers)"/>
  </node>

  <include file="$(dirname)/description.launch"/>
  <!-- Nodelet managers, one process each so that no crash takes another's nodelets with it:
       driver_manager (the instrument drivers, drivers.launch), nav_manager (the navigation filter,
       navigation.launch), control_manager (the vehicle controller, controller.launch),
       sonde_manager (the profiler) and dock_manager (the light detector). Each is respawned. -->

  <group if="$(arg drivers)">
    <!-- The simulated instruments on 127.0.0.1 (ports in sim_sensors.yaml = config/sim_ports.yaml). -->
    <node pkg="endurance_sim" type="device_emulators" name="device_emulators" required="true"
          output="screen">
      <param name="world_file" value="$(arg world_file)"/>
      <param name="vehicle_file" value="$(dirname)/../config/vehicle.yaml"/>
      <param name="sensors_file" value="$(arg sensors_file)"/>
    </node>
    <include file="$(dirname)/drivers.launch">
      <arg name="ports" value="$(dirname)/../config/sim_ports.yaml"/>
      <arg name="camera" value="false"/>
      <arg name="sonar" value="$(arg sonar)"/>
    </include>
    <include file="$(dirname)/navigation.launch">
      <arg name="initial_position" value="$(arg initial_position)"/>
      <arg name="checkpoint_file" value="$(arg checkpoint_file)"/>
    </include>
    <!-- Sonde profiler (Profile action server; endurance_sonde/launch/profiler.launch's node in this
         manager) on the drivers' winch, altimeter and sonde; the sonde's simulated bottom camera
         renders on the profiler's picture triggers. -->
    <node pkg="nodelet" type="nodelet" name="sonde_manager" args="manager" output="screen"
          respawn="true" respawn_delay="1"/>
    <node pkg="nodelet" type="nodelet" name="profiler" output="screen"
          args="load endurance_sonde/ProfilerNodelet sonde_manager" respawn="true"
          respawn_delay="1">
      <rosparam command="load" file="$(find endurance_sonde)/config/profiler.yaml"/>
    </node>
    <!-- The profiler casts only while mission/ice_pick says SETTLED: without the executive, a
         detector that restarts itself (mode always) so that a cast commanded by hand works. -->
    <group if="$(arg ice_pick_monitor)">
      <rosparam command="load" file="$(dirname)/../config/mission.yaml"/>
      <node pkg="nodelet" type="nodelet" name="ice_pick" output="screen"
            args="load endurance_mission/IcePickNodelet sonde_manager" respawn="true"
            respawn_delay="1">
        <param name="mode" value="always"/>
      </node>
    </group>
    <node pkg="endurance_sim" type="bottom_camera" name="bottom_camera" output="screen">
      <param name="world_file" value="$(arg world_file)"/>
    </node>
  </group>

  <!-- The setpoint watchdog in front of the controller checks against the simulated lake's map. -->
  <include file="$(dirname)/controller.launch">
    <arg name="odom" value="$(eval 'nav/odom' if drivers else 'sim/ground_truth')"/>
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="envelope_file" value="$(arg envelope_file)"/>
  </include>

  <!-- Vision docking (endurance_dock/launch/docking.launch's nodes in this manager): the simulator
       renders the upward camera on sim time; detector and Dock server as on the vehicle, on the
       filter's odometry (on ground truth without the drivers). -->
  <group if="$(arg docking)">
    <node pkg="endurance_sim" type="upward_camera" name="upward_camera" output="screen">
      <param name="world_file" value="$(arg world_file)"/>
      <param name="calibration_file" value="$(dirname)/../config/camera_up.yaml"/>
      <param name="rate" value="10.0"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="dock_manager" args="manager" output="screen"
          respawn="true" respawn_delay="1"/>
    <node pkg="nodelet" type="nodelet" name="light_detector" output="screen"
          args="load endurance_dock/LightDetector dock_manager" respawn="true" respawn_delay="1">
      <remap from="image_raw" to="camera_up/image_raw"/>
      <remap from="camera_info" to="camera_up/camera_info"/>
      <rosparam command="load" file="$(find endurance_dock)/config/light_detector.yaml"/>
    </node>
    <node pkg="endurance_dock" type="dock_server" name="dock_server" output="screen">
      <rosparam command="load" file="$(find endurance_dock)/config/dock.yaml"/>
      <remap unless="$(arg drivers)" from="nav/odom" to="sim/ground_truth"/>
    </node>
  </group>

  <include if="$(arg rviz)" file="$(dirname)/rviz.launch">
    <arg name="config" value="$(arg rviz_config)"/>
  </include>
</launch>
