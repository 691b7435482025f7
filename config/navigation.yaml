# Lake-specific settings of the navigation filter (endurance_nav/NavFilterNodelet), loaded by
# launch/navigation.launch over the package's documented defaults
# (src/endurance_nav/config/nav_filter.yaml). The water column's T/S file and the initial position
# are set by the launch file (paths and the deployment point).
water:
  extrapolate_salinity: true   # West Lake Bonney's deep brine is beyond EOS-80's 42 PSU
# The transponders' ids and their frames in map (config/frames.yaml).
transponders: {B01: usbl_transponder, B02: usbl_transponder_b02}
usbl:
  # The Taylor Glacier face (config/lake/west_lake_bonney.yaml `glacier_face`): acoustic reflector;
  # fixes taken within ~usbl/reflector_clearance of it are distrusted (seed: multipath at the
  # face).
  reflectors: [[[-1262.0, -760.0], [-1248.0, -420.0], [-1240.0, -60.0], [-1246.0, 300.0],
                [-1258.0, 560.0], [-1270.0, 760.0]]]
# A restarted filter extrapolates the time it was down from its checkpoint. Without odometry the
# controller idles the thrusters and the vehicle coasts to rest under its quadratic drag:
# surge quadratic_drag / (mass + added surge mass) of config/vehicle.yaml = 1400 / (1300 + 900).
restore_drag_per_mass: 0.636  # [1/m]
# A crash (SIGKILL, a segfault) writes no last checkpoint: the restarted filter coasts from the
# last periodic one, while the vehicle kept its speed until the controller's odom_timeout
# (0.5 s) after the crash. Up to one period of cruising is extrapolated as coasting: at 0.5 m/s a
# 1 s period puts up to ~0.3 m into the resumed position (measured 0.19-0.44 m restart jumps in
# sim_navigation), 0.2 s a fifth of that. Five small file writes a second.
checkpoint_period: 0.2        # [s]
