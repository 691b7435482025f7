<library path="lib/libendurance_mission_nodelets">
  <class name="endurance_mission/VehicleControllerNodelet"
         type="endurance_mission::VehicleControllerNodelet" base_class_type="nodelet::Nodelet">
    <description>Velocity setpoints (surge, sway, heave/depth hold, yaw rate/heading hold) to
      per-thruster forces on thrusters/command.</description>
  </class>
</library>
