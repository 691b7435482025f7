<launch>
  <!-- The navigation filter nodelet: imu/data, dvl/data, depth/{fwd,aft}/pressure, usbl/fix in;
       nav/odom, nav/status, nav/usbl_{accepted,rejected}, tf map->odom->base_link out. It reads the
       sensor mounting from the URDF's tf and the transponder from map->usbl_transponder
       (description.launch). -->
  <arg name="initial_position" default="[0.0, 0.0, -3.5]" doc="[m] map, where the vehicle is deployed"/>
  <arg name="checkpoint_file" default="$(env HOME)/.ros/endurance_nav.ckpt"
       doc="state saved for a restart ('' disables)"/>
  <arg name="water_csv" default="$(dirname)/../config/lake/west_lake_bonney_water.csv"/>
  <!-- The filter runs in a process of its own (endurance_nav/nav_filter_node hosts the nodelet),
       so that a crash in it (seed Mission 16 lost the vehicle's position to a software failure)
       takes down nothing else: the drivers, the controller and the profiler run in their own
       managers. respawn: if the process dies (SIGKILL, segfault) it is started again and resumes
       from its checkpoint; with an invalid parameter it exits non-zero, naming the parameter. -->
  <node pkg="endurance_nav" type="nav_filter_node" name="nav_filter" output="screen"
        respawn="true" respawn_delay="1">
    <rosparam command="load" file="$(find endurance_nav)/config/nav_filter.yaml"/>
    <rosparam command="load" file="$(dirname)/../config/navigation.yaml"/>
    <rosparam param="initial_position" subst_value="true">$(arg initial_position)</rosparam>
    <param name="water/ts_csv" value="$(arg water_csv)"/>
    <param name="checkpoint_file" value="$(arg checkpoint_file)"/>
  </node>
</launch>
