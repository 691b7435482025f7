<library path="lib/libendurance_dock_nodelets">
  <class name="endurance_dock/LightDetector" type="endurance_dock::LightDetectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Blinking-light detector and tracker for the upward camera: image_raw + camera_info in,
      light_target (endurance_msgs/LightTarget) and light_debug (candidates red, target blue) out.
    </description>
  </class>
</library>
