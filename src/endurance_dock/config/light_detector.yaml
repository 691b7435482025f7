# endurance_dock/LightDetector parameters (private). Defaults are in the code; this file documents
# them. Units: grey levels (0..255), pixels, seconds, radians.
threshold: 200          # [grey, 1..255] a pixel belongs to a blob at or above it
adaptive_offset: 0      # [grey, 0..255] > 0: threshold rises to (mean of a subsample + this)
min_area: 3.0           # [px^2] smaller blobs are noise
max_area: 5000.0        # [px^2] larger blobs are sunlit ice
min_roundness: 0.5      # [0..1] blob area / bounding-circle area
min_contrast: 40.0      # [grey, 0..255] blob mean minus the ring around it
max_candidates: 32      # [1..4096] kept by decreasing area
history_span: 4.0       # [s, 0.5..60] seen/unseen history (the seed: 24 frames at ~6 Hz)
history_capacity: 256   # [frames, 8..4096] per track; keeps the span up to 64 Hz
match_gate: 0.17453292519943295   # [rad, (0, pi]] 10 deg: longer track-candidate edges are culled
max_size_ratio: 2.0     # [1..100] edges joining sizes more different than this are culled
min_run: 0.1            # [s, 0..1] shorter seen/unseen runs are flicker, not blinks
score_threshold: 4      # [1..1000] seen/unseen transitions that make a blinking light
max_tracks: 64          # [1..1024]
max_age: 1.0            # [s, 0.05..10] a track unobserved longer is not reported (stale): longer
                        # than the dark phase of the slowest blink (0.625 s at 0.8 Hz) + a 6 Hz frame
motion_gate: 0.035      # [rad, (0, pi]] with camera motion: gate around each track's predicted
                        # direction (2 deg) ...
motion_gate_fraction: 0.3   # [0..5] ... + this share of the predicted displacement
motion:                 # camera motion from imu/data (angular rates in base_link) and nav/odom
  enabled: true         # false: the paper's fixed match_gate only
  light_depth: -0.5     # [m, -10..10] the lamp (above the water in the shaft)
  ice_depth: 3.5        # [m, 0..50] ice underside around the hole (distractors' range)
  camera_height: 0.85   # [m, -5..5] camera above base_link (endurance.urdf)
  timeout: 0.5          # [s, (0, 10]] older imu/data or nav/odom: no prediction (fixed gate)
