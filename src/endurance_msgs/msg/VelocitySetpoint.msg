# Setpoint for the low-level vehicle controller (endurance_mission/vehicle_controller).
# Horizontal velocities are in base_link (FLU); heave is world up. A setpoint older than the
# controller's `setpoint_timeout` is dropped and the thrusters go idle (the vehicle floats up).
uint8 DEPTH_MODE_VELOCITY = 0    # use `heave`
uint8 DEPTH_MODE_HOLD = 1        # hold `depth`
uint8 DEPTH_MODE_IDLE = 2        # vertical thrusters off (buoyancy takes the vehicle up)

uint8 HEADING_MODE_RATE = 0      # use `yaw_rate`
uint8 HEADING_MODE_HOLD = 1      # hold `heading`

Header header
float64 surge                    # [m/s] base_link x
float64 sway                     # [m/s] base_link y
float64 heave                    # [m/s] world up (+z), used with DEPTH_MODE_VELOCITY
float64 yaw_rate                 # [rad/s] about world z, CCW positive, used with HEADING_MODE_RATE
uint8 depth_mode                 # DEPTH_MODE_*
float64 depth                    # [m] positive down below the water line, used with DEPTH_MODE_HOLD
uint8 heading_mode               # HEADING_MODE_*
float64 heading                  # [rad] ENU yaw (0 = east, CCW positive), used with HEADING_MODE_HOLD
