# The harder simulated upward camera (endurance_sim UpwardCameraRenderer scene fields), read by
# `render_frames --scene` and bench_dock_dynamics. Every field left out keeps the renderer's
# default (src/endurance_sim/include/endurance_sim/camera/upward_camera_renderer.h). The docking
# figures are measured on it; the tracker was tuned on render seed 1 and is reported on seed 2.

# Sensor: a longer shutter smears everything that moves (the blur the detector must live with
# at close range), and a noisier sensor.
exposure: 0.02            # [s, (0, 0.5]] (default 0.008)
read_noise: 4.0           # [grey, [0, 50]] 1-sigma (default 2)
shot_noise: 0.2           # [grey/grey, [0, 10]] (default 0.05)

# Ice: rougher texture, and sun patches where the ice is thin that are larger and brighter than
# the lamp (the lamp is 0.04 m at 900 grey before attenuation): they saturate like it, and the
# round ones of lamp size pass every shape gate. Only their steadiness tells them apart.
texture_contrast: 0.45    # [-, [0, 2]] (default 0.3)
sun_spots: 8              # [0, 100] (default 5)
sun_spot_min_radius: 0.06 # [m] (default 0.05)
sun_spot_max_radius: 0.35 # [m] (default 0.2)
sun_spot_min_level: 1000  # [grey] (default 500)
sun_spot_max_level: 1800  # [grey] (default 900)
reflections: 12           # [0, 100] small steady specular reflections (default 8)

# Transient glints: sun on ice crystals and particles, one frame each, anywhere; each starts a
# track whose birth is a transition.
glints_per_frame: 1.5     # [0, 50] Poisson mean
glint_level: 900          # [grey]
glint_radius_px: 1.5      # [px]

# Glare on the dark lamp's glass (the sky in the glass while the lamp is off): faint, small and
# beside its centre. Near the top of the ascent it crosses the threshold and blinks in anti-phase
# with the lamp.
glare_level: 400          # [grey] (default 600)
glare_radius: 0.012       # [m] (default 0.01)
glare_offset: 0.02        # [m]

# Auto exposure: the gain chases a mean image level; under the hole's shadow it rises (the ice
# around brightens toward the threshold), over sunlit ice it falls (the lamp dims).
auto_exposure: true
exposure_target: 80       # [grey]
exposure_time_constant: 0.4  # [s]
exposure_gain_min: 0.6
exposure_gain_max: 2.5

# The lamp near the rim of the hole is partly hidden: only the part seen through the shaft is
# drawn, so it shrinks and its centroid shifts as it goes behind the ice.
rim_occlusion: true
