<launch>
  <!-- Re-creates the parsed device topics from the raw bytes of a recording, e.g. after a
       parser fix: run this, then `rosbag play` the bag with its clock option, playing only the
       raw topics (/raw/ahrs /raw/dvl /raw/depth_fwd /raw/depth_aft /raw/usbl /raw/altimeter
       /raw/sonde /raw/spooler). The parsed topics appear under the namespace `ns` (default
       "reparsed") so they do not mix with the parsed topics the bag may already hold. -->
  <arg name="ns" default="reparsed"/>
  <arg name="manager" default="reparse_manager"/>
  <arg name="sonde_columns" default="unix_time,depth:m,conductivity:S/m,temperature:degC,pressure:Pa,ph,orp:V,chlorophyll,turbidity,cdom,ambient_light"/>
  <arg name="depth_unit" default="psi"/>
  <param name="use_sim_time" value="true"/>

  <group ns="$(arg ns)">
    <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>

    <node pkg="nodelet" type="nodelet" name="ahrs" args="load endurance_driver/ahrs $(arg manager)">
      <param name="raw_input_topic" value="/raw/ahrs"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="dvl" args="load endurance_driver/dvl $(arg manager)">
      <param name="raw_input_topic" value="/raw/dvl"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="depth_fwd" args="load endurance_driver/depth $(arg manager)">
      <param name="raw_input_topic" value="/raw/depth_fwd"/>
      <param name="topic_ns" value="depth/fwd"/>
      <param name="frame_id" value="depth_fwd_link"/>
      <param name="unit" value="$(arg depth_unit)"/>
      <param name="address" value="1"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="depth_aft" args="load endurance_driver/depth $(arg manager)">
      <param name="raw_input_topic" value="/raw/depth_aft"/>
      <param name="topic_ns" value="depth/aft"/>
      <param name="frame_id" value="depth_aft_link"/>
      <param name="unit" value="$(arg depth_unit)"/>
      <param name="address" value="2"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="usbl" args="load endurance_driver/usbl $(arg manager)">
      <param name="raw_input_topic" value="/raw/usbl"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="altimeter" args="load endurance_driver/altimeter $(arg manager)">
      <param name="raw_input_topic" value="/raw/altimeter"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="sonde" args="load endurance_driver/sonde $(arg manager)">
      <param name="raw_input_topic" value="/raw/sonde"/>
      <param name="columns" value="$(arg sonde_columns)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="spooler" args="load endurance_driver/spooler $(arg manager)">
      <param name="raw_input_topic" value="/raw/spooler"/>
    </node>
  </group>
</launch>
