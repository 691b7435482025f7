# Health of the navigation filter, published with every odometry update batch (~1 Hz or faster).
uint8 MODE_INITIALISING = 0
uint8 MODE_DEAD_RECKONING = 1    # IMU + DVL (+ depth), no accepted USBL fix recently
uint8 MODE_AIDED = 2             # a USBL fix was accepted within the aiding timeout
uint8 MODE_INERTIAL_ONLY = 3     # no DVL lock: coasting on accelerometers
uint8 MODE_RESUMED = 4           # restarted from a checkpoint, covariance inflated

Header header                    # frame_id = map
uint8 mode                       # MODE_*
bool dvl_lock                    # DVL bottom lock in the last update
float64 time_since_dvl_lock      # [s]
bool depth_fwd_ok                # forward pressure sensor passes the cross-check
bool depth_aft_ok                # aft pressure sensor passes the cross-check
uint32 usbl_fixes_accepted
uint32 usbl_fixes_rejected
float64 time_since_usbl_fix      # [s] since the last accepted fix; -1 if none yet
float64 distance_travelled       # [m] integrated horizontal path length
float64 estimated_drift          # [m] 1-sigma horizontal position uncertainty (sqrt of the larger eigenvalue)
geometry_msgs/Vector3 map_to_odom # [m] current map->odom offset (the USBL correction)
string message                   # human-readable reason for the current mode
