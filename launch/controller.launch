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
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
        output="screen" respawn="true" respawn_delay="1"/>
  <!-- respawn on the loader too: when its manager dies the bond breaks, the loader exits, and the
       respawned loader loads the controller into the respawned manager. -->
  <node pkg="nodelet" type="nodelet" name="vehicle_controller"
        args="load endurance_mission/VehicleControllerNodelet $(arg manager)"
        respawn="true" respawn_delay="1">
    <param name="vehicle_file" value="$(arg vehicle_file)"/>
    <param name="rate" value="20.0"/>
    <param name="setpoint_timeout" value="1.0"/>
    <remap from="odom" to="$(arg odom)"/>
  </node>
</launch>
