<library path="lib/libendurance_sonde_nodelet">
  <class name="endurance_sonde/ProfilerNodelet" type="endurance_sonde::ProfilerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Sonde profiler: Profile action server, manual-mode service, binned profiles, sonde_link tf.</description>
  </class>
</library>
