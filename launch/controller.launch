<launch>
  <!-- Low-level vehicle controller: cmd/velocity (endurance_msgs/VelocitySetpoint) -> thrusters/command.
       `odom` is the navigation filter's nav/odom on the vehicle; in simulation before the filter runs
       it may be remapped to sim/ground_truth. -->
  <!-- Its own manager process by default: a crash elsewhere (a driver, the profiler, vision) must
       not take the thrusters' controller with it, nor the other way round. -->
  <arg name="manager" default="control_manager"/>
  <arg name="start_manager" default="true" doc="start a manager of that name here (respawned)"/>
  <arg name="odom" default="nav/odom"/>
  <arg name="vehicle_file" default="$(dirname)/../config/vehicle.yaml"/>
  <!-- The setpoint watchdog, in the controller's process (the executive runs in another): every
       source's cmd/velocity is checked against the safety envelope and the survey map and reaches
       the controller as cmd/velocity_checked. watchdog:=false: the controller listens to
       cmd/velocity directly. -->
  <arg name="watchdog" default="true" doc="check every setpoint against the envelope first"/>
  <arg name="world_file" default="$(dirname)/../config/lake/west_lake_bonney.yaml"
       doc="the lake's world file: the watchdog's survey map"/>
  <arg name="envelope_file" default="$(dirname)/../config/mission_envelope.yaml"
       doc="the safety envelope the watchdog enforces"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
        output="screen" respawn="true" respawn_delay="1"/>
  <!-- respawn on the loaders too: when their manager dies the bond breaks, the loaders exit, and
       the respawned loaders load their nodelets into the respawned manager. -->
  <node if="$(arg watchdog)" pkg="nodelet" type="nodelet" name="setpoint_watchdog"
        args="load endurance_mission/SetpointWatchdog $(arg manager)"
        respawn="true" respawn_delay="1">
    <param name="world_file" value="$(arg world_file)"/>
    <param name="envelope_file" value="$(arg envelope_file)"/>
    <param name="odom_timeout" value="0.5"/>
    <param name="lookahead" value="3.0"/>
    <remap from="odom" to="$(arg odom)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="vehicle_controller"
        args="load endurance_mission/VehicleControllerNodelet $(arg manager)"
        respawn="true" respawn_delay="1">
    <param name="vehicle_file" value="$(arg vehicle_file)"/>
    <param name="rate" value="20.0"/>
    <param name="setpoint_timeout" value="1.0"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap if="$(arg watchdog)" from="cmd/velocity" to="cmd/velocity_checked"/>
  </node>
</launch>
