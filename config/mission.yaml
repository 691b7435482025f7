# endurance_mission executive and ice-pick parameters (private; launch/mission.launch loads them).
# The mission itself (points, transit, casts) is a file of config/missions/.
executive:
  rate: 5.0                  # [Hz, 1..50] state machine and guidance steps
  state_rate: 1.0            # [Hz, 1..50] mission/state at least this often (and on every transition)
  start_delay: 5.0           # [s, 0..3600] with auto_start: navigation this long before the descent
  odom_timeout: 0.5          # [s] an older nav/odom is no navigation
  action_timeout: 30.0       # [s] a Dock or Profile goal not accepted by its server this long fails
  executive:
    arrive_radius: 3.0       # [m, 0.1..100] a point is reached inside this horizontal distance
    dock_handover_radius: 5.0  # [m] RETURN hands over to the Dock ascent (spiral search) inside this
    nav_timeout: 2.0         # [s] no navigation this long: rest against the ice until it is back
    max_drift_sigma: 10.0    # [m] navigation 1-sigma beyond which the vehicle holds under the ice
    ice_pick_timeout: 180.0  # [s] to float up and settle against the ice, else the point is skipped
    profile_attempts: 2      # casts tried at a point before it is skipped
    dock_attempts: 2         # Dock ascents before the vehicle holds near the hole for the operator
  guidance:
    hold_gain: 0.1           # [1/s] lateral hold during an ice-pick: speed per metre of drift
    hold_speed: 0.15         # [m/s]
    acceptance_radius: 2.0   # [m] the leg's end (the executive's arrive_radius decides arrival)

ice_pick:
  mode: on_request           # the executive starts each ice-pick
  rate: 10.0                 # [Hz] mission/ice_pick
  odom_timeout: 1.0          # [s]
  # base_link resting against the ice: the ice's mean draft (3.2 m, config/lake) + the hull's
  # half-height (0.8 m, config/vehicle.yaml).
  contact_depth: 4.0         # [m]
  contact_tolerance: 0.6     # [m] the underside's undulations (+-0.26 m) and the draft's uncertainty
  min_rise: 0.3              # [m] risen this far before a stop counts (a depth hold also "stops")
  stop_rate: 0.02            # [m/s] |depth rate| below it the rise has stopped
  contact_time: 2.0          # [s]
  settle_speed: 0.05         # [m/s] horizontal speed below it the vehicle is still
  settle_time: 5.0           # [s]
  leave_rate: 0.05           # [m/s] sinking faster: left the ice
  bump_accel: 0.5            # [m/s^2] the touch seen by the IMU (reported, not required)
  timeout: 170.0             # [s] from the start to settled (inside the executive's 180 s)
