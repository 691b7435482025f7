# The safety envelope of every mission (endurance_mission's struct Envelope, read by
# readEnvelope): the mission planner checks plans against it before anything moves, and the
# setpoint watchdog (endurance_mission/SetpointWatchdog, launch/controller.launch) enforces it on
# every setpoint the controller receives. Each key is optional (the default in brackets) and
# range-checked; an unknown key is warned about.
min_transit_depth: 3.0    # [m] below the water line, under the ice's keels; [0, 50]
max_transit_depth: 12.0   # [m] above West Lake Bonney's halocline; (0, 100], > min_transit_depth
max_transit_speed: 1.0    # [m/s] horizontal; (0, 2]
shore_keep_out: 30.0      # [m] from the shore (water depth 0); [0, 1000]
glacier_keep_out: 50.0    # [m] from the Taylor Glacier face; [0, 1000]
cast_clearance: 2.0       # [m] of water beyond the ice draft and a cast's target height; [0, 20]
# [m] around the melt hole the depth floor and the keep-outs do not apply: the descent and the
# ascent pass through the ice; [0, 200]
hole_zone_radius: 15.0
