<launch>
  <!-- rosbag record of a mission, lz4-compressed and split, by named topic profile:
         field  everything needed to re-parse the instruments' bytes and re-navigate afterwards
                (raw/* of every driver, the parsed sensors, navigation, mission, profiler,
                docking, control, diagnostics, tf, the sonde camera's bottom pictures (a few
                per cast); the simulator's truth when it runs);
         debug  the field profile plus the upward camera's images and the rviz markers.
       Usage: roslaunch launch/record.launch profile:=field bag:=/data/mission.bag
       (split files are named mission_0.bag, mission_1.bag, ...; split_mb:=0 writes one file).
       launch/replay.launch plays such a bag back through the drivers and the filter. -->
  <arg name="profile" default="field" doc="field or debug"/>
  <arg name="bag" default="$(env HOME)/endurance_mission.bag" doc="output bag path"/>
  <arg name="split_mb" default="1024" doc="split into files of this size [MB]; 0: one file"/>
  <arg name="field_topics" default="/raw/ahrs /raw/dvl /raw/depth_fwd /raw/depth_aft /raw/usbl
    /raw/altimeter /raw/sonde /raw/spooler /raw/sonar /sonar/scan /imu/data /dvl/data /dvl/twist
    /depth/fwd/pressure /depth/aft/pressure /depth/fwd/depth /depth/aft/depth /usbl/fix
    /sonde/sample /sonde/altimeter /spooler/state /spooler/command /nav/odom /nav/status
    /nav/usbl_accepted /nav/usbl_rejected /mission/state /mission/ice_pick /cmd/velocity
    /cmd/velocity_checked /thrusters/command /watchdog/event /profile/goal /profile/result
    /profile/feedback /profile/status /profile/binned /dock/goal /dock/result /dock/feedback
    /dock/status /light_target /diagnostics /rosout /tf /tf_static /sonde/camera/image_raw
    /sonde/camera/camera_info /sim/ground_truth /sim/contacts"/>
  <arg name="debug_topics" default="/camera_up/image_raw /camera_up/camera_info /light_debug
    /mission/markers /profile/markers /mapping/voxels /mapping/returns /dock_server/markers /dock_server/planned_spiral /dock_server/flown_path
    /sim/world_markers"/>
  <arg name="topics" value="$(eval field_topics if profile == 'field' else field_topics + ' ' + debug_topics if profile == 'debug' else profile_must_be_field_or_debug)"/>

  <node if="$(eval int(split_mb) > 0)" pkg="rosbag" type="record" name="record_$(arg profile)"
        args="--lz4 --split --size=$(arg split_mb) -O $(arg bag) $(arg topics)" output="screen"/>
  <node unless="$(eval int(split_mb) > 0)" pkg="rosbag" type="record" name="record_$(arg profile)"
        args="--lz4 -O $(arg bag) $(arg topics)" output="screen"/>
</launch>
