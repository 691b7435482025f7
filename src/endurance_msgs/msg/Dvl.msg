# One Doppler velocity log ensemble (bottom track), as decoded from a Teledyne RDI PD0 ensemble.
# Field set follows ds_sensor_msgs/Dvl and marine_acoustic_msgs/Dvl so a DVL user finds what they
# expect. header.stamp = time of validity (instrument time, or arrival time minus the configured
# latency); header.frame_id = the DVL's frame (dvl_link).

uint8 VELOCITY_MODE_BOTTOM = 1
uint8 VELOCITY_MODE_WATER = 2

uint8 COORDINATE_BEAM = 0
uint8 COORDINATE_INSTRUMENT = 1
uint8 COORDINATE_SHIP = 2
uint8 COORDINATE_EARTH = 3

Header header
time instrument_time             # [s] the DVL's own real-time clock for this ensemble
time arrival_time                # [s] host time when the ensemble's last byte arrived
uint32 ensemble_number           # instrument ensemble counter

uint8 velocity_mode              # VELOCITY_MODE_*
uint8 coordinate_mode            # COORDINATE_* of the instrument output that was decoded
bool bottom_lock                 # true when a valid bottom-track velocity solution exists

# Velocity of the vehicle relative to the bottom, in header.frame_id (the DVL's FLU frame), i.e. the
# negative of the measured bottom velocity; NaN when bottom_lock is false.
geometry_msgs/Vector3 velocity   # [m/s] dvl_link
float64[9] velocity_covar        # [m^2/s^2] row-major; -1 in [0] when unknown
float64 error_velocity           # [m/s] RDI error velocity (consistency of the 4-beam solution)

float64 altitude                 # [m] mean vertical range to the bottom over good beams; NaN if none
float64 course_gnd               # [rad] course over ground, ENU (0 = east, CCW positive); NaN if unknown
float64 speed_gnd                # [m/s] horizontal speed over ground; NaN if unknown
uint8 num_good_beams             # beams with a valid bottom-track range and velocity (0..4)
bool three_beam_solution         # true when the velocity was solved from three beams
float64 sound_speed              # [m/s] speed of sound used by the instrument
float64 temperature              # [degC] transducer temperature
float64 salinity                 # [PSU] salinity setting of the instrument

# Per beam (4 beams, Janus configuration), in dvl_link.
geometry_msgs/Vector3[4] beam_unit_vec   # unit vector from the transducer along each beam
bool[4] beam_valid               # beam has a valid range and velocity
float64[4] range                 # [m] slant range to the bottom along the beam; NaN when invalid
float64[4] range_covar           # [m^2]; -1 when unknown
float64[4] beam_velocity         # [m/s] radial velocity along the beam (positive toward transducer); NaN when invalid
float64[4] beam_velocity_covar   # [m^2/s^2]; -1 when unknown
uint8[4] beam_correlation        # [counts] bottom-track correlation magnitude per beam
uint8[4] beam_amplitude          # [counts] bottom-track evaluation amplitude per beam
uint8[4] beam_percent_good       # [%] bottom-track percent good per beam
