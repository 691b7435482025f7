<library path="lib/libendurance_mission_rviz">
  <class name="endurance_mission/MissionPanel" type="endurance_mission::MissionPanel"
         base_class_type="rviz::Panel">
    <description>The operator's panel for the mission executive: mission state and its reason,
      navigation and drift, energy against the reserve, points and casts, the ice-pick, notes, and
      the operator's requests (start, pause, resume, abort to home, skip point, restart search)
      with the executive's answer.</description>
  </class>
</library>
