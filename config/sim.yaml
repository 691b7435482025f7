# endurance_sim lake_sim parameters: loaded into the node's private namespace by the launch file
# (`rosparam load`), which also sets ~world_file (config/lake/west_lake_bonney.yaml) and
# ~vehicle_file (config/vehicle.yaml). Units SI; pose in `map` (ENU, z up, depth = -z).

physics_rate: 200.0         # [Hz] fixed physics step, 100..2000 (and fast enough for the contact stiffness); /clock advances by 1/physics_rate
real_time_factor: 1.0       # 1.0 = real time, 0 = as fast as the CPU allows, up to 100
ground_truth_rate: 100.0    # [Hz] sim time, sim/ground_truth (and tf when ~publish_tf), 1..physics_rate
contacts_rate: 10.0         # [Hz] sim time, sim/contacts, 0.1..physics_rate
start_delay: 2.0            # [s] wall clock held at the initial time so other nodes connect, 0..60
command_timeout: 0.5        # [s] sim time; older thruster commands -> zero thrust, 0.01..10

# Start 5 m east of the melt hole at 5 m depth, facing east: with idle thrusters the slightly
# buoyant vehicle floats up and rests against the ice underside.
initial_pose: {x: 5.0, y: 0.0, z: -5.0, yaw: 0.0}   # [m], [rad]

contact:
  stiffness: 5.0e+5         # [N/m] penalty stiffness of one full hull face against a surface
  damping_ratio: 1.0        # [-] of the penalty spring against the vehicle's heave mass
  friction: 0.3             # [-] Coulomb coefficient, wet ice / sediment
  slip_velocity: 0.01       # [m/s] below it friction is viscous (regularised Coulomb, no stick-slip)
  release_gap: 0.01         # [m] a contact ends when the hull is this far from the surface
