# Thrust per thruster, in the order of config/vehicle.yaml `thrusters.units`.
# Positive thrust pushes the vehicle along the thruster's `direction` (base_link).
Header header
float64[] thrust                 # [N]
