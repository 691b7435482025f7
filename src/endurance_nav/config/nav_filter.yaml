# endurance_nav/NavFilterNodelet parameters (private namespace). Defaults are in code; this file
# documents them. Units SI, frames REP-103/105.
map_frame: map
odom_frame: odom
base_frame: base_link
publish_tf: true            # map->odom and odom->base_link
use_tf_mounting: true       # read sensor mounting (base_link->*_link, map->usbl_transponder) from tf
tf_wait: 5.0                # [s] wall time to wait for tf at start, 0..120, then the values below
mounting:                   # fallbacks = src/endurance_mission/urdf/endurance.urdf
  imu:  {xyz: [0.0, 0.0, 0.10], rpy: [0.0, 0.0, 0.0]}
  dvl:  {xyz: [0.30, 0.0, -0.86], rpy: [0.0, 0.0, 0.0]}
  usbl: {xyz: [-0.35, 0.25, -0.90], rpy: [0.0, 0.0, 0.0]}
  depth_fwd: {xyz: [0.70, 0.0, -0.30]}
  depth_aft: {xyz: [-0.70, 0.0, -0.30]}
transponder: {xyz: [3.0, 0.0, -8.0]}   # [m] map, fallback of tf map->usbl_transponder
initial_position: [0.0, 0.0, -5.0]     # [m] map, where the filter starts (at the melt hole)
initial_horizontal_sigma: 5.0          # [m] keep above usbl/gate_cap_sigma (see nav_filter.h)
water:
  gravity: 9.80665                     # [m/s^2] 9.7..9.9
  surface_pressure: 101325.0           # [Pa] at the water line in the melt hole
  density: 1000.0                      # [kg/m^3] uniform column, 900..1400, unless a profile is set
  # ts_csv: /path/to/west_lake_bonney_water.csv      # depth_m, temperature_C, salinity_PSU columns
  extrapolate_salinity: false          # allow EOS-80 beyond 42 PSU (brines) for ts_csv
  # profile_depths: [0.0, 12.0, 20.0, 40.0]            # [m] strictly increasing
  # profile_densities: [1000.0, 1000.5, 1080.0, 1110.0]  # [kg/m^3] (fresh lens over brine)
odom:
  # The process model is the instruments' error budget (datasheets and the paper), not the
  # simulator's parameters:
  accel_noise: 0.02          # [m/s^2/sqrt(Hz)] 3DM-GX5-25 noise density (25 ug/rtHz) plus the
                             # tilt leak of its 0.25 deg attitude error into the horizontal (0.04 m/s^2)
  accel_bias_walk: 0.0002    # [m/s^2/sqrt(s)]
  dvl_sigma: 0.003           # [m/s] Workhorse Navigator 600 kHz bottom-track single-ping precision
  # [-] speed-proportional: the datasheet's +-0.2 % long-term accuracy and the sound speed of the
  # fresh-water setting (ES0) in the lake's 0.4-2.5 PSU fresh lens (0.04-0.2 %), in quadrature
  dvl_sigma_scale: 0.003
  # [-] DR 1-sigma (radial) per distance at 1 km beyond the constant heading and scale errors the
  # USBL aiding estimates (usbl/heading_error_*, usbl/scale_error_*): what is left of dead
  # reckoning after them is the heading-dependent compass deviation and the AHRS's slow heading
  # wander, which the paper measured as a 50 % CEP of 0.1 % of distance travelled: radial RMS
  # = 1.2 x CEP50 for a circular error, so 0.0012.
  drift_fraction: 0.0012
dvl:
  min_altitude: 0.5          # [m] DVL minimum range
  max_altitude: 100.0        # [m]
  min_beams: 3               # 3..4
depth:
  sigma: 0.02                # [m]
  disagreement_bound: 0.3    # [m] between the two sensors
  jump_threshold: 0.3        # [m]
  stuck_window: 5.0          # [s]
usbl:
  sigma_constant: 0.9        # [m]
  sigma_per_range: 0.019     # [-]
  # Systematic dead-reckoning errors estimated with the offset (0 = not estimated):
  heading_error_sigma: 0.05  # [rad] prior 1-sigma of the AHRS heading error, 0..0.5 (~3 deg near
                             # the south magnetic pole)
  # [rad/sqrt(s)] 0..0.01: the heading error's change the aiding must follow, a magnetic AHRS's
  # slow wander and the deviation's change at each turn: about 0.2 deg in 10 min of a heading
  # accurate to 0.1 % of distance (0.0035 rad / sqrt(600 s))
  heading_error_walk: 1.4e-4
  heading_error_min_lever: 100.0  # [m] 0..1e5: only fixes of a transponder this far from the
                             # start update the heading error (nearer it is not observable)
  scale_error_sigma: 0.003   # [-] prior 1-sigma of the DVL scale error, 0..0.1 (datasheet +-0.2 %
                             # plus the sound-speed setting)
  scale_error_walk: 1.0e-6   # [1/sqrt(s)] 0..0.001
  gate_chi2: 13.82           # 2 dof 99.9 %
  gate_cap_sigma: 3.0        # [m] cap of the DR sigma inside the gates
  bias_chi2: 13.82
  window_size: 8
  confirm_count: 4
  hold_timeout: 30.0         # [s]
  max_fix_age: 60.0          # [s]
  # no_trust_zones: [[[x, y], [x, y], [x, y]], ...]   # polygons in map (shallow margins)
  # reflectors: [[[-1262, -760], [-1248, -420], [-1240, -60], [-1246, 300], [-1258, 560], [-1270, 760]]]
  reflector_clearance: 30.0  # [m] distrust fixes this close to a reflector polyline (glacier face)
aided_timeout: 60.0          # [s]
restore_speed_sigma: 0.1     # [m/s] unknown motion while the filter was down
restore_drag_per_mass: 0.0   # [1/m] 0..100, vehicle coasting while the filter was down (0 = constant velocity)
checkpoint_file: ""          # e.g. /var/lib/endurance/nav.ckpt; empty disables checkpoints
checkpoint_period: 1.0       # [s] 0.05..3600
resume_max_age: 600.0        # [s] older checkpoints are ignored
orientation_sigma: 0.01      # [rad] AHRS attitude 1-sigma for the odometry covariance
rate_sigma: 0.005            # [rad/s]
status_rate: 1.0             # [Hz] nav/status and diagnostics
odom_decimation: 1           # publish nav/odom every Nth AHRS sample
