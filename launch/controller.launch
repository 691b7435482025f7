<launch>
  <!-- Low-level vehicle controller: cmd/velocity (endurance_msgs/VelocitySetpoint) -> thrusters/command.
       `odom` is the navigation filter's nav/odom on the vehicle; in simulation before the filter runs
       it may be remapped to sim/ground_truth. -->
  <arg name="manager" default="endurance_manager"/>
  <arg name="odom" default="nav/odom"/>
  <arg name="vehicle_file" default="$(dirname)/../config/vehicle.yaml"/>
  <node pkg="nodelet" type="nodelet" name="vehicle_controller"
        args="load endurance_mission/VehicleControllerNodelet $(arg manager)">
    <param name="vehicle_file" value="$(arg vehicle_file)"/>
    <param name="rate" value="20.0"/>
    <param name="setpoint_timeout" value="1.0"/>
    <remap from="odom" to="$(arg odom)"/>
  </node>
</launch>
