<launch>
  <!-- Mission control: rviz with the mission view and the Mission panel, on the operator's computer,
       pointed at the vehicle's master:
         ROS_MASTER_URI=http://VEHICLE:11311 ROS_IP=THIS_COMPUTER roslaunch launch/mission_control.launch
       Nothing here commands the vehicle by itself: the panel's buttons call the executive's
       services (mission/start, pause, resume, abort, skip_point, restart_search). -->
  <arg name="config" default="mission_overview" doc="mission_overview, overview, melt_hole_approach or profiling"/>
  <node pkg="rviz" type="rviz" name="mission_control_rviz" args="-d $(dirname)/../rviz/$(arg config).rviz"
        required="true"/>
</launch>
