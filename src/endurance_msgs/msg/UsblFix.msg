# One USBL position fix of a transponder relative to the vehicle's transceiver, as decoded from a
# Kongsberg/Simrad $PSIMSSB sentence. header.stamp = time of validity (the fix's own time of day
# resolved against the host date, or arrival minus latency); header.frame_id = the transceiver's frame
# (usbl_link, FLU: x forward, y left, z up).

uint8 STATUS_OK = 0              # 'A' in $PSIMSSB: valid fix
uint8 STATUS_INVALID = 1         # 'V' in $PSIMSSB: the system reports the fix invalid

uint8 ORIENTATION_HEADING_UP = 0 # 'H': axes fixed to the vessel (transceiver) heading
uint8 ORIENTATION_NORTH_UP = 1   # 'N': axes rotated to north
uint8 ORIENTATION_EAST_UP = 2    # 'E'

Header header
time instrument_time             # [s] time of the fix from the sentence (hhmmss.ss on the host date)
time arrival_time                # [s] host time when the sentence arrived
string transponder_id            # e.g. "B42", "M17"
uint8 status                     # STATUS_*
string error_code                # the sentence's error code field, empty when none
uint8 orientation                # ORIENTATION_* of the decoded coordinates (converted to usbl_link below)
string filter                    # 'M' measured, 'F' filtered, 'P' predicted

geometry_msgs/Point position     # [m] transponder position in header.frame_id (FLU; z up, so a deeper transponder has z < 0)
float64 range                    # [m] slant range transceiver -> transponder
float64 expected_accuracy        # [m] 1-sigma horizontal accuracy reported by the system; NaN if absent
float64[9] position_covariance   # [m^2] row-major in header.frame_id, from the error model; -1 in [0] if unknown
