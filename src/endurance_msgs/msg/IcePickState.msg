# The ice-pick manoeuvre, as decided from what the vehicle measures (depth and its rate,
# horizontal speed, IMU): the one source of truth for the executive and the profiler.
uint8 IDLE = 0                   # no ice-pick under way
uint8 RISING = 1                 # vertical thrusters idle, floating up
uint8 CONTACT = 2                # stopped rising at the ice's draft: touching
uint8 SETTLED = 3                # touching and still: a cast may start
uint8 FAILED = 4                 # no rest against the ice within the timeout, or left it

Header header
uint8 state                      # IDLE..FAILED
string state_name                # the same, as text
string reason
float64 time_in_state            # [s]
float64 depth                    # [m] of base_link below the water line, as measured
bool bump_seen                   # the IMU saw the touch
