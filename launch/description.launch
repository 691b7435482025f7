<launch>
  <!-- Vehicle description (URDF -> robot_state_publisher) and the static lake frames.
       Used on the vehicle, in simulation and for bag replay alike. -->
  <arg name="frames_file" default="$(dirname)/../config/frames.yaml"/>
  <param name="robot_description" textfile="$(find endurance_mission)/urdf/endurance.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="10.0"/>
  </node>
  <node pkg="endurance_mission" type="frame_publisher" name="lake_frames">
    <rosparam command="load" file="$(arg frames_file)"/>
  </node>
</launch>
