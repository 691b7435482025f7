<launch>
  <!-- Sonde profiler nodelet. Topics are relative: push a namespace from the including file. -->
  <arg name="manager" default="sonde_manager" doc="nodelet manager to load into"/>
  <arg name="start_manager" default="true" doc="start a manager of that name here"/>
  <arg name="config" default="$(find endurance_sonde)/config/profiler.yaml"/>
  <arg name="odom" default="nav/odom"
       doc="vehicle odometry (nav/odom from the navigation filter; sim/ground_truth without one)"/>
  <arg name="ice_pick" default="mission/ice_pick"
       doc="the mission's ice-pick state (endurance_msgs/IcePickState); a cast needs it SETTLED"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)"
        args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="profiler" output="screen"
        args="load endurance_sonde/ProfilerNodelet $(arg manager)">
    <rosparam command="load" file="$(arg config)"/>
    <remap from="nav/odom" to="$(arg odom)"/>
    <remap from="mission/ice_pick" to="$(arg ice_pick)"/>
  </node>
</launch>
