<library path="lib/libendurance_nav_nodelet">
  <class name="endurance_nav/NavFilterNodelet" type="endurance_nav::NavFilterNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Navigation filter: AHRS + DVL dead reckoning, two cross-checked depth sensors, gated USBL
      aiding with multipath defence; publishes nav/odom, tf map-odom-base_link, nav/status.
    </description>
  </class>
</library>
