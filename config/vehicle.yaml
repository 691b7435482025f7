# ENDURANCE vehicle model shared by the simulator (dynamics) and the low-level controller
# (thrust allocation). Frames: base_link is FLU (x forward, y left, z up, REP-103); the origin is the
# centre of the vehicle's bounding cylinder. Geometry must agree with
# src/endurance_mission/urdf/endurance.urdf.
vehicle:
  # Hull: a squat vertical cylinder that fits the 2 m melt hole with ~10 cm radial clearance.
  hull_radius: 0.9            # [m]
  hull_height: 1.6            # [m]
  mass: 1300.0                # [kg] in-air mass (the seed vehicle was ~1.2-1.3 t)
  # Net buoyancy: slightly positive so that with idle thrusters the vehicle floats up and rests
  # against the ice underside (a safe failure mode under an ice cover).
  net_buoyancy: 25.0          # [N] buoyancy minus weight, +z up
  centre_of_buoyancy: [0.0, 0.0, 0.25]   # [m] base_link; above the CG gives a righting moment
  centre_of_gravity: [0.0, 0.0, 0.0]     # [m] base_link
  inertia_diag: [420.0, 420.0, 530.0]    # [kg m^2] Ixx, Iyy, Izz about the CG
  # Added mass, diagonal, body frame [kg] (surge, sway, heave) and [kg m^2] (roll, pitch, yaw).
  # A short cylinder: roughly the mass of displaced water in the lateral directions.
  added_mass: [900.0, 900.0, 1400.0, 150.0, 150.0, 60.0]
  # Quadratic drag 0.5 * rho * Cd * A folded into one coefficient per axis:
  # force = -k * v * |v|  [N s^2 / m^2], torque = -k * w * |w|  [N m s^2 / rad^2].
  quadratic_drag: [1400.0, 1400.0, 1700.0, 400.0, 400.0, 300.0]
  linear_drag: [60.0, 60.0, 80.0, 40.0, 40.0, 40.0]   # [N s/m], [N m s/rad], low-speed damping

# Thrusters: position [m] and unit thrust direction in base_link. Commands on `thrusters/command`
# are forces [N] in this order; positive = along `direction`.
thrusters:
  max_thrust: 150.0           # [N] per thruster, both directions
  time_constant: 0.15         # [s] first-order thrust response
  units:
    # Four horizontal thrusters at the rim, vectored at 45 deg: surge, sway and yaw.
    - {name: fwd_port,  position: [ 0.55,  0.55, 0.0], direction: [ 0.7071067811865476, -0.7071067811865476, 0.0]}
    - {name: fwd_stbd,  position: [ 0.55, -0.55, 0.0], direction: [ 0.7071067811865476,  0.7071067811865476, 0.0]}
    - {name: aft_port,  position: [-0.55,  0.55, 0.0], direction: [ 0.7071067811865476,  0.7071067811865476, 0.0]}
    - {name: aft_stbd,  position: [-0.55, -0.55, 0.0], direction: [ 0.7071067811865476, -0.7071067811865476, 0.0]}
    # Two vertical thrusters fore and aft: heave and pitch.
    - {name: vert_fwd,  position: [ 0.45,  0.0, 0.3], direction: [0.0, 0.0, 1.0]}
    - {name: vert_aft,  position: [-0.45,  0.0, 0.3], direction: [0.0, 0.0, 1.0]}

# Energy (endurance_mission: the executive's energy model and the mission planner). The seed paper
# gives no battery figures; these are this stack's stated assumptions for a ~1.3 t hovering AUV of
# its class, to be replaced by the vehicle's measured values:
power:
  battery_wh: 6000.0          # [Wh] usable capacity (assumption)
  # Kept for the end of any mission: a full docking search (three spirals of up to 100 m radius at
  # 0.3 m/s, ~25 min) and the ascent, at the hotel load plus ~1 kW of search thrust: ~550 Wh.
  reserve_wh: 600.0           # [Wh]
  hotel_w: 300.0              # [W] computers, navigation sensors, sonde, lights (assumption)
  # Thruster power by momentum theory: P = T^1.5 / (eta * sqrt(2 rho A)), A = pi d^2 / 4.
  propeller_diameter: 0.2     # [m]
  propulsive_efficiency: 0.35 # [-] motor, drive and propeller together (typical 0.3-0.4)
  cast_minutes: 12.0          # [min] planned per cast: ice-pick, profile to the bottom, stow
