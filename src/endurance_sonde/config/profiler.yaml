# Sonde profiler parameters (private to the profiler nodelet). SI units; defaults shown are the
# code's defaults unless marked. Every value is validated at start: a bad one stops the nodelet
# with a fatal message naming it and its allowed range.

# Frames (no leading '/')
spooler_frame: spooler_link      # cable exit on the vehicle (from the URDF)
sonde_frame: sonde_link          # published by the profiler, hanging under spooler_frame
altimeter_frame: sonde_altimeter_link  # under sonde_frame at -altimeter_offset, x axis down
camera_frame: sonde_camera_optical_frame  # bottom camera, beside the altimeter, z axis down
map_frame: map                   # frame of the binned profile's cast position

control_rate: 20.0               # [Hz] winch command rate
spooler_timeout: 0.5             # [s] spooler state older than this stops the winch (FAULT_HOLD)
odom_timeout: 1.0                # [s] odometry (nav/odom) or ice-pick state (mission/ice_pick)
                                 # older than this = not ice-picked

# Ice-pick confirmation: the mission's ice-pick state (mission/ice_pick) SETTLED for
# ice_pick_stable_time before the descent; any other state or a stale one during the descent or at
# the bottom retracts the sonde
ice_pick_stable_time: 2.0            # [s]
ice_pick_timeout: 120.0              # [s] give up if not confirmed by then

# Bottom prior: vehicle depth + dvl_depth_offset + DVL altitude (sigma prior_sigma), unless a
# known bottom depth at the grid point is given (> 0)
dvl_depth_offset: 0.86           # [m] DVL transducer below the vehicle depth reference (base_link;
                                 # dvl_link in the URDF; code default 0)
dvl_timeout: 5.0                 # [s] older DVL altitudes are not used
prior_sigma: 0.5                 # [m] slope + lateral offset between the DVL spot and the sonde
known_bottom_depth: -1.0         # [m] <= 0: none
known_bottom_sigma: 0.3          # [m]

# Spool (drum) geometry and the encoder
drum_radius: 0.05                # [m] bare core
cable_diameter: 0.004            # [m]
layer_pitch: 0.004               # [m] radial growth per layer
drum_width: 0.10                 # [m] between the flanges
cable_length: 50.0               # [m] on the drum when stowed
counts_per_rev: 4096.0           # [counts] per motor revolution
gear_ratio: 20.0                 # motor revolutions per drum revolution
max_motor_count_rate: 204800.0   # [counts/s] (3000 rpm)

# Winch motion limits (S-curve)
max_velocity: 0.6                # [m/s]
max_acceleration: 0.15           # [m/s^2]
max_jerk: 0.3                    # [m/s^3]

# Cast
spooler_depth_offset: 0.8        # [m] cable exit below the vehicle depth reference (base_link;
                                 # spooler_link in the URDF; code default 0.3)
default_target_height: 1.0       # [m] above the bottom (goal 0 = this)
default_descent_speed: 0.25      # [m/s]
default_ascent_speed: 0.5        # [m/s]
default_bin_size: 0.1            # [m]
cable_reserve: 2.0               # [m] never paid out
min_clearance: 0.4               # [m] hard payout limit above the estimated bottom ...
clearance_sigmas: 3.0            # ... plus this many height sigmas
dead_reckoning_speed: 0.1        # [m/s] descent speed without altimeter lock
lost_timeout: 10.0               # [s] estimate lost this long -> abort and retract
arrive_tolerance: 0.03           # [m]
settle_time: 1.0                 # [s] at the target before turning around
imaging_rise: 1.0                # [m] LED on, pictures while rising this much
imaging_speed: 0.05              # [m/s]
image_spacing: 0.1               # [m] one picture per this much rise
led_warmup: 0.2                  # [s] 0..10, LED on this long before the first picture: the lamp
                                 # is steady and its command reaches the camera before the trigger
stow_slow_zone: 1.0              # [m] payout below which the ascent slows to stow_speed
stow_speed: 0.1                  # [m/s]
max_cast_time: 3600.0            # [s]

# Stall / tension
max_following_error: 0.15        # [m] reference minus measured payout
stall_time: 0.5                  # [s]
motor_torque_constant: 0.1       # [N m/A]
current_sign: 1.0                # +1 when a positive motor current hauls in
sonde_wet_weight: 30.0           # [N]
slack_fraction: 0.3              # tension below this x weight while paying out = slack
overload_factor: 4.0             # tension above this x weight = snag

# Height estimator
altimeter_offset: 0.3            # [m] altimeter face below the sonde's pressure port (code default 0)
altimeter_min_range: 0.1         # [m] PA500 blanking
altimeter_max_range: 50.0        # [m]
pressure_sigma: 0.02             # [m]
altimeter_sigma: 0.02            # [m] (+0.2 % of range)
lock_timeout: 1.5                # [s] locked while the last accepted return is this recent
max_height_sigma: 0.6            # [m] beyond this the estimate is LOST
manual_timeout: 600.0            # [s] longest manual move
