# One sample of the profiling sonde's nine instruments plus its depth. header.stamp = time of
# validity; header.frame_id = sonde_link. NaN marks an instrument that gave no value in this line.
Header header
time arrival_time                # [s] host time the line arrived
uint32 sequence                  # sonde's own sample counter when it has one, else the driver's
float64 depth                    # [m] sonde depth below the water line (positive down), from its pressure
float64 conductivity             # [S/m]
float64 temperature              # [degC] ITS-90
float64 pressure                 # [Pa] absolute sea pressure at the sonde (gauge, minus atmosphere)
float64 ph                       # [pH units]
float64 orp                      # [V] oxidation-reduction potential
float64 chlorophyll              # [ug/L] chlorophyll-a fluorescence
float64 turbidity                # [NTU]
float64 cdom                     # [ppb QSE] coloured dissolved organic matter fluorescence
float64 ambient_light            # [umol photons m^-2 s^-1] PAR
float64 salinity                 # [PSU] derived by the sonde when provided; NaN otherwise
