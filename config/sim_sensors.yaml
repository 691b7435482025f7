# Device emulators of endurance_sim (node `device_emulators`): what each simulated instrument
# serves on 127.0.0.1, at which rate, and its error model. Every error parameter cites its source.
# Mounts are in base_link [m] and agree with src/endurance_mission/urdf/endurance.urdf.
# Numbers in exponent form must be written 1.0e+5 (YAML 1.1 of rosparam).
seed: 20240615                 # random generator seed: runs are reproducible

ahrs:                          # LORD MicroStrain 3DM-GX5-25, MIP binary over TCP
  port: 5101
  rate: 100.0                  # [Hz] seed vehicle's AHRS rate (issue 3)
  mount: [0.0, 0.0, 0.10]      # [m] imu_link
  heading_bias: 0.035          # [rad] ~2 deg: magnetic heading bias near the south magnetic pole
                               # (seed paper: heading errors dominated DR drift)
  heading_noise: 0.0087        # [rad] 1-sigma, 0.5 deg: 3DM-GX5-25 datasheet dynamic heading accuracy
  attitude_noise: 0.0035       # [rad] 1-sigma roll/pitch, 0.2 deg: 3DM-GX5-25 datasheet
  gyro_noise: 0.0015           # [rad/s] 1-sigma per sample: datasheet noise density 0.005 deg/s/rtHz x sqrt(100 Hz) x ~3
  gyro_bias: 0.0002            # [rad/s] constant per axis, ~8 deg/h in-run bias stability (datasheet)
  accel_noise: 0.002           # [m/s^2] 1-sigma: datasheet 25 ug/rtHz x sqrt(100 Hz) x ~8
  # Heading errors that do not cancel on a closed path. The shapes and relative sizes are the
  # instrument's: the 3DM-GX5-25 datasheet gives +-0.8 deg (typical) dynamic heading accuracy,
  # shared here between the residual deviation of a hard/soft-iron calibration (one-cycle,
  # two-cycle in the true heading, phases drawn per seed) and a slow wander of the AHRS's heading
  # under a weak horizontal field (inclination about -80 deg in the Dry Valleys).
  heading_deviation_one_cycle: 0.0087  # [rad] 0.5 deg amplitude
  heading_deviation_two_cycle: 0.0044  # [rad] 0.25 deg amplitude
  heading_wander: 0.0087       # [rad] 0.5 deg stationary 1-sigma, first-order Gauss-Markov
  heading_wander_tau: 600.0    # [s] time constant
  # Calibration, done once: the level of the three terms above that gives the paper's dead
  # reckoning, 50 % CEP of 0.1 % of distance travelled at West Lake Bonney, over a mission mix
  # like the paper's (bench_nav_missions --calibration: grid profiling missions of 1-2.5 km with
  # rests under the ice and out-and-backs). Never retuned for a test.
  heading_error_level: 0.25
  gyro_bias_instability: 0.000039  # [rad/s] 8 deg/h: datasheet in-run bias instability, Gauss-Markov
  gyro_bias_tau: 300.0         # [s] time constant of the bias wander

dvl:                           # Teledyne RDI Workhorse Navigator 600 kHz, PD0 over TCP
  port: 5102
  rate: 5.0                    # [Hz] seed vehicle ~5 Hz (issue 3)
  mount: [0.30, 0.0, -0.86]    # [m] dvl_link, beams 30 deg from vertical, Janus
  beam_angle: 30.0             # [deg] (PD0 carries degrees)
  velocity_noise: 0.003        # [m/s] 1-sigma per axis: Workhorse 600 kHz BT single-ping std ~0.3 % of
                               # 1 m/s at 5 Hz averaging (RDI Workhorse Navigator datasheet)
  scale_factor_bias: 0.002     # [-] +0.2 % velocity scale error: datasheet long-term accuracy +-0.2 %
  range_noise: 0.02            # [m] 1-sigma slant range
  min_range: 0.7               # [m] minimum altitude for bottom track (datasheet 0.7 m; seed
                               # Mission 15 lost bottom lock when the vehicle sat too low)
  max_range: 90.0              # [m] 600 kHz bottom-track range (datasheet)
  bubbles_dropout: 0.6         # [-] probability a ping is lost under fault dvl_bubbles (seed Mission 2:
                               # melt bubbles under the ice blinded the DVL)
  bubbles_velocity_noise: 0.05 # [m/s] extra 1-sigma under dvl_bubbles
  # Sound speed: the Workhorse computes it from its transducer thermistor, the depth and the
  # salinity setting (EZ1111101, ES0: the fresh-water setting a lake team would use). The lake's
  # fresh lens holds 0.4-2.5 PSU above the halocline (config/lake/west_lake_bonney_water.csv), so
  # the assumed speed is 0.5-3 m/s low and the velocities 0.04-0.2 % short, more with depth.
  sound_speed: 0.0             # [m/s] 0 = computed; 1400..1600 a fixed EC setting
  salinity: 0.0                # [PSU] the ES setting
  # [rad] roll, pitch, yaw of the DVL head against the AHRS left by the mounting: 0.1, 0.1 and
  # 0.25 deg, the residual of an in-situ alignment calibration (Kinsey & Whitcomb 2007, IEEE JOE)
  misalignment: [0.0017, -0.0017, 0.0044]

depth:                         # two Paroscientific Digiquartz 8CDP-series, P4 continuous, over TCP
  rate: 10.0                   # [Hz] each (issue 3)
  resolution: 0.006            # [m] 6 mm depth resolution (issue 3, seed vehicle depth sensors)
  noise: 0.002                 # [m] 1-sigma: Digiquartz 0.01 % FS of 20 m range
  unit: psi                    # Paroscientific UN=1 (the driver's default unit)
  sensors:
    - {name: depth_fwd, port: 5103, address: 1, mount: [0.70, 0.0, -0.30]}
    - {name: depth_aft, port: 5104, address: 2, mount: [-0.70, 0.0, -0.30]}

usbl:                          # Kongsberg HiPAP-class USBL, $PSIMSSB over UDP to the driver's port
  port: 5105                   # [UDP] destination port on 127.0.0.1
  mount: [-0.35, 0.25, -0.90]  # [m] usbl_link
  period_min: 2.0              # [s] fixes every 2-5 s (seed paper)
  period_max: 5.0
  delay_min: 0.3               # [s] a fix leaves the transceiver this long after its time of validity
  delay_max: 0.7               # (processing after the reply; assumed, uniform), stamped with that time
  horizontal_sigma_base: 0.9   # [m] horizontal 1-sigma = base + factor x range, per axis (seed paper)
  horizontal_sigma_factor: 0.019
  vertical_sigma: 3.0          # [m] the vertical is unusable in the ice/halocline waveguide (seed paper)
  dropout: 0.15                # [-] probability a fix is missing (seed paper: intermittent fixes)
  multipath_depth: 7.0         # [m] water shallower than this at the vehicle causes multipath (seed paper)
  multipath_glacier_distance: 100.0  # [m] near the glacier face too (seed paper)
  multipath_offset: 8.0        # [m] offset magnitude, oriented by the vehicle heading against the wall
  expected_accuracy: true      # print the 1-sigma in the ExpectedAccuracy field

altimeter:                     # Tritech PA500 on the sonde, ASCII range lines over TCP
  port: 5106
  rate: 10.0                   # [Hz] (issue 3)
  noise: 0.01                  # [m] 1-sigma: PA500 resolution 1 mm, accuracy ~1 cm (datasheet)
  max_range: 50.0              # [m] PA500 at 500 kHz (datasheet)
  soft_bottom_depth: 30.0      # [m] bottom deeper than this is soft ooze (seed: dropouts over soft bottom)
  soft_bottom_dropout: 0.3     # [-] probability of no echo there
  offset_below_sonde: 0.3      # [m] transducer face below the sonde's pressure port (the sonde's
                               # mechanical drawing; = endurance_sonde's altimeter_offset)

sonde:                         # multi-parameter sonde, CSV lines over TCP (driver's default columns)
  port: 5107
  rate: 10.0                   # [Hz] (issue 3)
  columns: "unix_time,depth:m,conductivity:S/m,temperature:degC,pressure:Pa,ph,orp:V,chlorophyll,turbidity,cdom,ambient_light"
  offset_below_hull: 0.5       # [m] stowed sonde hangs this far below the hull bottom
  # 1-sigma noise per channel, from typical Hydrolab/YSI sonde specifications.
  temperature_noise: 0.005     # [degC]
  conductivity_noise: 0.001    # [S/m]
  pressure_noise: 50.0         # [Pa]
  ph_noise: 0.01
  orp_noise: 0.002             # [V]
  chlorophyll_noise: 0.02      # [ug/L]
  turbidity_noise: 0.05        # [NTU]
  cdom_noise: 0.1              # [ppb]
  light_noise: 0.05            # [umol/m^2/s]

spooler:                       # Copley Accelnet servo drive of the sonde winch, ASCII over TCP
  port: 5108
  node: -1                     # CAN node id (-1: the directly addressed drive)
  counts_per_meter: 1.0e+5     # [counts/m] of cable (the spooler driver's default)
  max_payout: 60.0             # [m] cable on the drum (lake max depth ~40 m)
  max_speed: 0.5               # [m/s] winch motor limit (seed profiler: slow descents, 0.1 m bins)
  idle_current: 0.4            # [A] holding current
  current_per_speed: 3.0       # [A per m/s] load of hauling the sonde
  unloaded_current: 0.05       # [A] the sonde resting on the floor: no load on the cable

sonar:                         # Blue Robotics Ping360 scanning sonar, Ping protocol (serial tunnelled over TCP)
  port: 5109
  baud: 115200                 # [bit/s] emulated serial link: each reply takes 10 bits/byte to send
  # base_link -> sonar_link; MUST equal the URDF's sonar_joint (endurance_mission/urdf). sonar_link z
  # (the head's axis) along base_link +x, x along base_link -z: head angle 0 straight down, 100 grad
  # (+90 deg) to port, 200 grad up at the ice.
  mount_xyz: [0.85, 0.0, -0.40]          # [m]
  mount_rpy: [0.0, 1.5707963267948966, 0.0]  # [rad] URDF roll, pitch, yaw
  # No sound speed: the emulated head measures time; an echo lands at its two-way travel time
  # through the lake's water column (its sound speed at each depth), the driver turns time into
  # range with the sound speed it is told (config/drivers.yaml).
  beam_along: 2.0              # [deg] fan width in the scan plane (Ping360 datasheet)
  beam_across: 25.0            # [deg] fan width across it
  rays_along: 3                # sub-rays across the 2 deg
  rays_across: 9               # sub-rays across the 25 deg
  echo_level: 230.0            # [counts] normal incidence on the axis (TVG compensates spreading)
  edge_gain: 0.5               # two-way beam pattern at the fan's edge
  absorption: 0.1              # [dB/m] one way
  grazing_limit: 80.0          # [deg] incidence beyond which no echo comes back
  noise_floor: 8.0             # [counts] mean sample noise
  noise: 3.0                   # [counts] 1-sigma sample noise
  ringdown: 0.3                # [m] saturated samples after the transmit pulse

device_disconnect_duration: 3.0  # [s] sim time the emulators refuse connections under fault device_disconnect
