<launch>
  <!-- Vision docking: the light detector nodelet (in an existing manager) and the Dock action
       server. Topics are relative: push a namespace from the including launch file. -->
  <arg name="manager" default="dock_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="camera" default="camera_up"/>
  <arg name="detector_params" default="$(find endurance_dock)/config/light_detector.yaml"/>
  <arg name="dock_params" default="$(find endurance_dock)/config/dock.yaml"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)"
        args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="light_detector" output="screen"
        args="load endurance_dock/LightDetector $(arg manager)">
    <remap from="image_raw" to="$(arg camera)/image_raw"/>
    <remap from="camera_info" to="$(arg camera)/camera_info"/>
    <rosparam command="load" file="$(arg detector_params)"/>
  </node>
  <node pkg="endurance_dock" type="dock_server" name="dock_server" output="screen">
    <rosparam command="load" file="$(arg dock_params)"/>
  </node>
</launch>
