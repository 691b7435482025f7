<launch>
  <!-- The navigation filter nodelet: imu/data, dvl/data, depth/{fwd,aft}/pressure, usbl/fix in;
       nav/odom, nav/status, nav/usbl_{accepted,rejected}, tf map->odom->base_link out. It reads the
       sensor mounting from the URDF's tf and the transponder from map->usbl_transponder
       (description.launch). -->
  <arg name="manager" default="endurance_manager" doc="an existing nodelet manager"/>
  <arg name="initial_position" default="[0.0, 0.0, -3.5]" doc="[m] map, where the vehicle is deployed"/>
  <arg name="checkpoint_file" default="$(env HOME)/.ros/endurance_nav.ckpt"
       doc="state saved for a restart ('' disables)"/>
  <arg name="water_csv" default="$(dirname)/../config/lake/west_lake_bonney_water.csv"/>
  <!-- respawn: if the filter dies (seed Mission 16 lost the vehicle's position to a software
       failure) it is loaded again and resumes from its checkpoint. -->
  <node pkg="nodelet" type="nodelet" name="nav_filter"
        args="load endurance_nav/NavFilterNodelet $(arg manager)" output="screen"
        respawn="true" respawn_delay="1">
    <rosparam command="load" file="$(find endurance_nav)/config/nav_filter.yaml"/>
    <rosparam command="load" file="$(dirname)/../config/navigation.yaml"/>
    <rosparam param="initial_position" subst_value="true">$(arg initial_position)</rosparam>
    <param name="water/ts_csv" value="$(arg water_csv)"/>
    <param name="checkpoint_file" value="$(arg checkpoint_file)"/>
  </node>
</launch>
