# State of the sonde winch (spooler servo), from the Copley drive. header.frame_id = spooler_link.
uint8 MODE_DISABLED = 0
uint8 MODE_IDLE = 1              # enabled, holding position
uint8 MODE_VELOCITY = 2
uint8 MODE_POSITION = 3
uint8 MODE_FAULT = 4

Header header
uint8 mode                       # MODE_*
int64 encoder_counts             # [counts] motor encoder position
float64 payout                   # [m] cable paid out past the fairlead (0 = stowed)
float64 payout_rate              # [m/s] positive = paying out (sonde going down)
float64 motor_current            # [A] actual motor current
float64 following_error          # [counts] commanded minus actual position
uint32 fault_register            # Copley latched fault register (0xA4) bits (0 = no fault)
bool stowed                      # sonde seated in its cradle (payout ~0 and limit switch)
