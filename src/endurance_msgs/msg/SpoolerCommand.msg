# A command to the sonde winch, translated by the spooler driver into Copley ASCII commands.
uint8 STOP = 0                   # decelerate to rest and hold
uint8 VELOCITY = 1               # run at `payout_rate`
uint8 POSITION = 2               # move to `payout` with the given limits
uint8 DISABLE = 3                # disable the amplifier (brake holds)
uint8 CLEAR_FAULT = 4

Header header
uint8 command                    # STOP, VELOCITY, POSITION, DISABLE, CLEAR_FAULT
float64 payout                   # [m] target payout for POSITION (0 = stowed)
float64 payout_rate              # [m/s] signed rate for VELOCITY (positive = pay out)
float64 max_rate                 # [m/s] speed limit for POSITION; <= 0 uses the driver's default
float64 max_accel                # [m/s^2] acceleration limit; <= 0 uses the driver's default
