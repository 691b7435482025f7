# A cast's binned profile, published by the profiler when a cast ends.
Header header                    # stamp = cast end; frame_id = map
uint32 cast_number
geometry_msgs/Point position     # [m] cast position in map (vehicle position while ice-picked)
time start_time
time end_time
float64 bin_size                 # [m]
string[] instrument_names        # e.g. conductivity, temperature, ...; units as in SondeSample
endurance_msgs/ProfileBin[] bins
uint32 total_samples             # every SondeSample recorded during the cast
