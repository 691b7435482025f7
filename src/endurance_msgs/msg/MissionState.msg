# State of the mission executive.
Header header
string plan_name
string state                     # e.g. IDLE, DESCEND_FROM_HOLE, TRANSIT, ICE_PICK, PROFILE, RETURN, DOCK, DONE, ABORTED
uint32 waypoint_index
uint32 waypoints_total
uint32 casts_done
string message
