# Contacts of the simulated hull with the lake (simulation only, on sim/contacts).
# Counts are contact events (entering contact) since the simulator started.
Header header
uint32 ice_contacts              # ice underside
uint32 bottom_contacts           # lake floor
uint32 hole_wall_contacts        # melt-hole wall
uint32 glacier_contacts          # glacier face
bool touching_ice                # in contact now
bool touching_bottom
bool touching_hole_wall
bool touching_glacier
float64 max_penetration          # [m] deepest hull penetration into any surface so far
