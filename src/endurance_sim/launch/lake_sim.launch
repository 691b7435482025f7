<launch>
  <!-- The lake simulator alone (the workspace's launch/sim.launch adds the description, the
       controller and rviz). It owns /clock, so every node runs on sim time. -->
  <arg name="config_dir" default="$(dirname)/../../../config"/>
  <arg name="world_file" default="$(arg config_dir)/lake/west_lake_bonney.yaml"/>
  <arg name="vehicle_file" default="$(arg config_dir)/vehicle.yaml"/>
  <arg name="sim_file" default="$(arg config_dir)/sim.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="publish_tf" default="false"/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="endurance_sim" type="lake_sim" name="lake_sim" required="true" output="screen">
    <rosparam command="load" file="$(arg sim_file)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="vehicle_file" value="$(arg vehicle_file)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="publish_tf" value="$(arg publish_tf)"/>
  </node>
</launch>
