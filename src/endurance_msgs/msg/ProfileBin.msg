# Statistics of one depth bin of a sonde cast. Arrays are indexed by Profile.instrument_names.
float64 depth_top                # [m] shallow edge of the bin, positive down
float64 depth_bottom             # [m] deep edge of the bin
uint32 count                     # samples in the bin
float64[] mean                   # per instrument, in the unit of SondeSample
float64[] std                    # per instrument, sample standard deviation (NaN when count < 2)
