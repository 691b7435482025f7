<launch>
  <!-- The default simulated mission: the West-Lake-Bonney-like lake, the vehicle's dynamics, its
       description and controller. `make run` starts this; `make run RVIZ=1` adds rviz. -->
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="world_file" default="$(dirname)/../config/lake/west_lake_bonney.yaml"/>
  <arg name="sim_file" default="$(dirname)/../config/sim.yaml"/>
  <arg name="manager" default="endurance_manager"/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="endurance_sim" type="lake_sim" name="lake_sim" required="true" output="screen">
    <param name="world_file" value="$(arg world_file)"/>
    <param name="vehicle_file" value="$(dirname)/../config/vehicle.yaml"/>
    <rosparam command="load" file="$(arg sim_file)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <!-- No navigation filter yet in this launch: the simulator provides map->base_link. -->
    <param name="publish_tf" value="true"/>
  </node>

  <include file="$(dirname)/description.launch"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <include file="$(dirname)/controller.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="odom" value="sim/ground_truth"/>
  </include>

  <include if="$(arg rviz)" file="$(dirname)/rviz.launch">
    <arg name="config" value="overview"/>
  </include>
</launch>
