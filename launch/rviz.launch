<launch>
  <!-- Operator view. config: overview (lake, vehicle), melt_hole_approach, profiling. -->
  <arg name="config" default="overview"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../rviz/$(arg config).rviz" required="false"/>
</launch>
