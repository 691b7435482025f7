<library path="lib/libendurance_mission_nodelets">
  <class name="endurance_mission/VehicleControllerNodelet"
         type="endurance_mission::VehicleControllerNodelet" base_class_type="nodelet::Nodelet">
    <description>Velocity setpoints (surge, sway, heave/depth hold, yaw rate/heading hold) to
      per-thruster forces on thrusters/command.</description>
  </class>
  <class name="endurance_mission/ExecutiveNodelet" type="endurance_mission::ExecutiveNodelet"
         base_class_type="nodelet::Nodelet">
    <description>The mission executive: the profiling mission from melt hole to melt hole (Dock
      and Profile action goals, setpoints, the ice-pick), mission/state and the operator's
      services.</description>
  </class>
  <class name="endurance_mission/IcePickNodelet" type="endurance_mission::IcePickNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Decides from depth, its rate, horizontal speed and the IMU whether the vehicle
      floats up, touches or rests against the ice; publishes mission/ice_pick.</description>
  </class>
  <class name="endurance_mission/SetpointWatchdog"
         type="endurance_mission::SetpointWatchdogNodelet" base_class_type="nodelet::Nodelet">
    <description>Checks every setpoint on cmd/velocity against the safety envelope
      (config/mission_envelope.yaml), the survey map and the odometry, and passes it on
      cmd/velocity_checked (the controller's input), changed only as far as a rule requires.</description>
  </class>
</library>
