# State of the mission executive (endurance_mission/Executive): published at >= 1 Hz and on every
# transition, each with its reason.
Header header
string plan_name
string state                     # IDLE, DESCEND_FROM_HOLE, TRANSIT, ICE_PICK, PROFILE, RETURN, DOCK, DONE, PAUSED, HOLD, ABORTED
string previous_state            # the state before the last transition
string reason                    # why the executive entered `state`
float64 time_in_state            # [s]
float64 elapsed                  # [s] since the mission started (0 before)
uint32 point_index               # the point being flown to or cast at (0-based)
uint32 points_total
uint32 casts_done
uint32 points_skipped
geometry_msgs/Point target       # [m] map: the current goal (a point, the hole); z = -depth
string ice_pick                  # IcePickState of the current ice-pick (IDLE outside one)
string nav_mode                  # of endurance_msgs/NavStatus: DEAD_RECKONING, AIDED, ..., or NONE
float64 horizontal_sigma         # [m] 1-sigma of the navigation estimate (NavStatus.estimated_drift)
float64 distance_travelled       # [m] since the mission started
float64 battery_wh               # [Wh] usable capacity (config/vehicle.yaml)
float64 energy_used_wh           # [Wh] by the energy model: hotel load + thrust power
float64 energy_left_wh           # [Wh]
float64 energy_reserve_wh        # [Wh] kept for a full spiral search and the ascent
string[] notes                   # points skipped, faults met, operator actions, in order
