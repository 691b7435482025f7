# endurance_dock dock_server parameters (private). Defaults are in the code; SI units.
# The hole is map -> melt_hole from tf (config/frames.yaml, published by frame_publisher), looked
# up at every goal; hole_x, hole_y are used only when that transform is missing (logged).
map_frame: map
hole_frame: melt_hole
hole_tf_timeout: 1.0      # [s, [0, 10]] wait for the transform at each goal
hole_x: 0.0               # [m] fallback map x of the melt hole axis
hole_y: 0.0               # [m] fallback map y
control_rate: 10.0        # [Hz, 1..100]
hold_after: 3.0           # [s, [0, 60]] after a preempt or abort, hover kept commanded this long
light_timeout: 1.0        # [s, (0, 10]] an older light_target counts as none
odom_timeout: 1.0         # [s, (0, 10]] an older nav/odom aborts the goal (hovering)
ice_depth: 3.5            # [m, (0, 50]] depth of the ice underside around the hole
light_depth: -0.5         # [m, [-10, surface_depth)] target light, above the hole
surface_depth: 0.9        # [m, [0, ice_depth)] ASCEND is done at or above it (base_link; the
                          # 1.6 m hull floats with its top at the water line at 0.8 m)
descend_depth: 8.0        # [m, (ice_depth, 1000]] DESCEND default stop depth
search_speed: 0.3         # [m/s, (0, 3]] along the spiral
waypoint_tolerance: 0.4   # [m, (0, 10]]
lost_timeout: 3.0         # [s, (0, 600]] light unseen this long: search again, or abort in the hole
max_light_age: 1.2        # [s, (0, 60]] a light_target whose last observation is older is stale:
                          # no light (the detector's max_age 1 s + latency); lost_timeout runs
                          # from the last observation
camera_height: 0.85       # [m, [-5, 5]] camera_up_link above base_link (endurance.urdf)
hull_top: 0.8             # [m, [0, 5]] hull top above base_link: lateral_sigma counts while it is
                          # above the ice underside (inside the hole)
spiral:
  camera_fov: 0.8         # [rad, (0.01, 3)] smallest full field of view of the upward camera
  overlap: 0.25           # [0, 0.9] footprint share seen again by the next arm
  min_arm_spacing: 0.3    # [m]
  max_arm_spacing: 10.0   # [m]
  drift_fraction: 0.002   # [0, 0.2] dead-reckoning error per metre travelled (0.2 % spec)
  drift_sigmas: 3.0       # [1, 10]
  min_radius: 2.0         # [m] first spiral never smaller
  max_radius: 100.0       # [m]
  restart_growth: 1.5     # [1, 10] r_max factor per automatic restart
  max_spirals: 3          # [1, 20] then the goal aborts (OUTCOME_ABORTED_NOT_FOUND)
  waypoint_spacing: 0.5   # [m]
lateral:                  # PD on the light's view angles
  kp: 3.0                 # [m/s per rad]
  kd: 0.3                 # [m/s per rad/s]
  max_speed: 0.25         # [m/s]
  mount_yaw: 0.0          # [rad] image top (-v) from base_link +x, CCW
vertical:                 # PID on depth, only while the light is centred
  kp: 0.3                 # [m/s per m]
  ki: 0.02                # [m/s per m s]
  kd: 0.05                # [m/s per m/s]
  max_speed: 0.15         # [m/s]
  centre_gate: 0.012      # [rad] light within this of the optical axis = centred
