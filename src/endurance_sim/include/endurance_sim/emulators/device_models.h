#pragma once

#include <endurance_driver/protocol/copley.h>
#include <endurance_driver/protocol/mip.h>
#include <endurance_driver/protocol/paroscientific.h>
#include <endurance_driver/protocol/pd0.h>
#include <endurance_driver/protocol/ping360.h>
#include <endurance_driver/protocol/psimssb.h>
#include <endurance_driver/protocol/sonde.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "endurance_sim/lake_world.h"
#include "endurance_sim/vehicle_dynamics.h"

namespace endurance_sim {
namespace emulators {

// What the instruments sense: the simulator's ground truth at one instant.
struct Truth {
  double time = 0.0;   // [s] sim time (also the instruments' clocks: Unix epoch + time)
  VehicleState state;  // pose in map, body velocities (FLU)
  Eigen::Vector3d specific_force = Eigen::Vector3d(0, 0, 9.81);  // [m/s^2] base_link, a - g
};

struct AhrsConfig {
  int port = 5101;
  double rate = 100.0;  // [Hz]
  Eigen::Vector3d mount = Eigen::Vector3d::Zero();
  double heading_bias = 0.0, heading_noise = 0.0, attitude_noise = 0.0;  // [rad]
  double gyro_noise = 0.0, gyro_bias = 0.0;                              // [rad/s]
  double accel_noise = 0.0;                                              // [m/s^2]
  // Heading errors that do not cancel on a closed path (optional fields, 0 = none), each scaled
  // by `heading_error_level` (the one calibration of the simulated dead reckoning):
  // deviation = one_cycle sin(psi + phi1) + two_cycle sin(2 psi + phi2) of the true heading psi
  // (residual hard- and soft-iron deviation after calibration), phases drawn per seed; a slowly
  // varying part, first-order Gauss-Markov of stationary 1-sigma `heading_wander` and time
  // constant `heading_wander_tau`.
  double heading_deviation_one_cycle = 0.0, heading_deviation_two_cycle = 0.0;  // [rad]
  double heading_wander = 0.0;         // [rad]
  double heading_wander_tau = 600.0;   // [s]
  double heading_error_level = 1.0;    // [-]
  // Gyro bias instability: first-order Gauss-Markov added to the constant bias, per axis.
  double gyro_bias_instability = 0.0;  // [rad/s]
  double gyro_bias_tau = 300.0;        // [s]
};

struct DvlConfig {
  int port = 5102;
  double rate = 5.0;
  Eigen::Vector3d mount = Eigen::Vector3d::Zero();
  double beam_angle = 30.0;  // [deg]
  double velocity_noise = 0.0, scale_factor_bias = 0.0, range_noise = 0.0;
  double min_range = 0.7, max_range = 90.0;  // [m] altitude window of bottom track
  double bubbles_dropout = 0.6, bubbles_velocity_noise = 0.05;
  // The sound speed the instrument assumes (optional fields): `sound_speed` > 0 is a fixed
  // setting (RDI EC command); 0 computes it from the transducer's temperature, the depth and the
  // configured `salinity` (EZ/ES commands), as a Workhorse does. Its velocities scale by
  // c_assumed / c_true, c_true the lake's at the transducer; PD0 reports c_assumed and the
  // salinity setting.
  double sound_speed = 0.0;  // [m/s]
  double salinity = 0.0;     // [PSU]
  // DVL head against the AHRS (base_link): roll, pitch, yaw [rad] of the misalignment the
  // mounting leaves (optional, 0 = none).
  Eigen::Vector3d misalignment = Eigen::Vector3d::Zero();
};

struct DepthSensorConfig {
  std::string name;
  int port = 5103;
  int address = 1;
  Eigen::Vector3d mount = Eigen::Vector3d::Zero();
};

struct DepthConfig {
  double rate = 10.0;
  double resolution = 0.006;  // [m]
  double noise = 0.0;         // [m]
  std::string unit = "psi";
  std::vector<DepthSensorConfig> sensors;
};

struct UsblConfig {
  int port = 5105;
  Eigen::Vector3d mount = Eigen::Vector3d::Zero();
  double period_min = 2.0, period_max = 5.0;  // [s]
  // [s] processing delay: a fix is sent this long after its time of validity (uniform)
  double delay_min = 0.3, delay_max = 0.7;
  double horizontal_sigma_base = 0.9, horizontal_sigma_factor = 0.019, vertical_sigma = 3.0;
  double dropout = 0.0;
  double multipath_depth = 7.0, multipath_glacier_distance = 100.0, multipath_offset = 8.0;
  bool expected_accuracy = true;
};

struct AltimeterConfig {
  int port = 5106;
  double rate = 10.0;
  double noise = 0.01, max_range = 50.0;
  double soft_bottom_depth = 30.0, soft_bottom_dropout = 0.3;
  // [m] transducer face below the sonde's pressure port: the sonde's lowest point (optional field
  // `offset_below_sonde`, 0 = at the port). endurance_sonde's `altimeter_offset` is the same
  // length.
  double offset_below_sonde = 0.0;
};

struct SondeConfig {
  int port = 5107;
  double rate = 10.0;
  std::string columns;
  double offset_below_hull = 0.5;  // [m]
  double temperature_noise = 0, conductivity_noise = 0, pressure_noise = 0, ph_noise = 0,
         orp_noise = 0, chlorophyll_noise = 0, turbidity_noise = 0, cdom_noise = 0, light_noise = 0;
};

struct SpoolerConfig {
  int port = 5108;
  int node = -1;                    // CAN node the drive answers as (-1: the addressed drive)
  double counts_per_meter = 1.0e5;  // [counts/m] of cable
  double max_payout = 60.0;         // [m] cable on the drum
  double max_speed = 0.5;           // [m/s] motor limit
  double idle_current = 0.4;        // [A]
  double current_per_speed = 3.0;   // [A per m/s]
  // [A] with the sonde resting on the floor: no weight on the cable, only the drum's friction
  // (optional field `unloaded_current`).
  double unloaded_current = 0.05;
};

// Blue Robotics Ping360 scanning sonar (Ping protocol), serial tunnelled over TCP.
struct SonarConfig {
  bool enabled = false;  // the file has a `sonar` section (optional: older files have none)
  int port = 5109;
  double baud = 115200.0;  // [bit/s] of the emulated serial link (10 bits per byte): transfer time
  // base_link -> sonar_link; must equal the URDF's sonar_joint. sonar_link: z = the head's rotation
  // axis, head angle 0 along x, +90 deg (100 grad) towards y.
  Eigen::Vector3d mount_xyz = Eigen::Vector3d(0.85, 0.0, -0.40);    // [m]
  Eigen::Vector3d mount_rpy = Eigen::Vector3d(0.0, M_PI / 2, 0.0);  // [rad] fixed axes x, y, z
  double beam_along = 2.0;      // [deg] full width in the scan plane
  double beam_across = 25.0;    // [deg] full width across the scan plane
  int rays_along = 3;           // sub-rays across beam_along (odd: one on the axis)
  int rays_across = 9;          // sub-rays across beam_across
  double echo_level = 230.0;    // [counts] normal incidence on the beam axis, before absorption
  double edge_gain = 0.5;       // two-way beam pattern at the fan's edge (1 on the axis)
  double absorption = 0.1;      // [dB/m] one way (~750 kHz in cold fresh water)
  double grazing_limit = 80.0;  // [deg] incidence beyond which a surface returns no echo
  double noise_floor = 8.0;     // [counts] mean of the sample noise
  double noise = 3.0;           // [counts] 1-sigma of the sample noise
  double ringdown = 0.3;        // [m] transducer ringdown saturating the first samples
};

// config/sim_sensors.yaml.
struct EmulatorConfig {
  std::uint32_t seed = 1;
  AhrsConfig ahrs;
  DvlConfig dvl;
  DepthConfig depth;
  UsblConfig usbl;
  AltimeterConfig altimeter;
  SondeConfig sonde;
  SpoolerConfig spooler;
  SonarConfig sonar;
  double disconnect_duration = 3.0;  // [s]
  double hull_height = 1.6;          // [m] from vehicle.yaml, for the sonde's stowed depth

  // Throws ConfigError naming the file, the field and the allowed range.
  static EmulatorConfig load(const std::string& path);
};

// Named faults of issue 3, switched by the fault-injection service.
enum class Fault : std::size_t {
  kDvlBubbles = 0,
  kDvlMinRange,
  kUsblMultipath,
  kUsblSilence,
  kAltimeterDropout,
  kDeviceDisconnect,
  kSonarDropout
};
constexpr std::size_t kFaultCount = 7;

class FaultSet {
 public:
  static const std::array<const char*, kFaultCount>& names();
  // Returns false (and a message listing the faults) for an unknown name.
  bool set(const std::string& name, bool enable, std::string* message);
  bool active(Fault f) const { return active_[static_cast<std::size_t>(f)]; }

 private:
  std::array<bool, kFaultCount> active_{};
};

// MIP AHRS: attitude (quaternion of the FRD sensor in NED), gyro, accel, internal time.
class AhrsModel {
 public:
  AhrsModel(const AhrsConfig& config, std::uint32_t seed);
  endurance_driver::protocol::mip::AhrsSample sample(const Truth& truth);
  std::vector<std::uint8_t> encode(const Truth& truth) {
    return endurance_driver::protocol::mip::encodeAhrs(sample(truth));
  }

 private:
  AhrsConfig config_;
  std::mt19937 rng_;
  // The slowly varying errors draw from their own generator, so the white noise sequence does not
  // depend on whether they are configured.
  std::mt19937 systematic_rng_;
  Eigen::Vector3d gyro_bias_;
  Eigen::Vector3d gyro_bias_wander_ = Eigen::Vector3d::Zero();
  double phase_one_cycle_ = 0.0, phase_two_cycle_ = 0.0;  // [rad]
  double heading_wander_ = 0.0;                           // [rad]
  double last_time_ = 0.0;
  bool started_ = false;

 public:
  // The heading error [rad] of the sample at `time` for the true ENU yaw `yaw` (constant bias,
  // deviation and wander; no white noise), advancing the slowly varying parts to `time`.
  double systematicHeadingError(double time, double yaw);
  // The current bias-instability part of the gyro bias [rad/s] (after the last sample).
  const Eigen::Vector3d& gyroBiasWander() const { return gyro_bias_wander_; }
};

// PD0 bottom-track ensembles in ship coordinates (RDI: bottom velocity relative to the DVL,
// axes 1 starboard, 2 forward, 3 up; range = vertical range per beam).
class DvlModel {
 public:
  DvlModel(const DvlConfig& config, std::uint32_t seed);
  endurance_driver::protocol::pd0::Ensemble ping(const Truth& truth, const LakeWorld& world,
                                                 const FaultSet& faults);
  std::vector<std::uint8_t> encode(const Truth& truth, const LakeWorld& world,
                                   const FaultSet& faults) {
    return endurance_driver::protocol::pd0::encodeEnsemble(ping(truth, world, faults));
  }
  // Slant range [m] along a beam (unit vector in map) from a point to the bottom, by marching;
  // infinity beyond max_range or when the beam reaches the ice first.
  static double beamRange(const LakeWorld& world, const Eigen::Vector3d& from,
                          const Eigen::Vector3d& direction, double max_range);

 private:
  DvlConfig config_;
  std::mt19937 rng_;
  std::uint32_t ensemble_ = 0;

 public:
  // [m/s] the sound speed the instrument assumes for water at `temperature` [degC] and `depth` [m]
  // (the fixed setting, or computed with the salinity setting).
  double assumedSoundSpeed(double temperature, double depth) const;
};

// Digiquartz pressure replies (P4 continuous) for one of the depth sensors.
class DepthModel {
 public:
  DepthModel(const DepthConfig& config, std::size_t sensor, std::uint32_t seed);
  endurance_driver::protocol::paro::PressureSample sample(const Truth& truth,
                                                          const LakeWorld& world);
  std::string encode(const Truth& truth, const LakeWorld& world);

 private:
  DepthConfig config_;
  DepthSensorConfig sensor_;
  endurance_driver::protocol::paro::Unit unit_;
  std::mt19937 rng_;
};

// $PSIMSSB fixes of the transponder in the transceiver's heading-up frame.
class UsblModel {
 public:
  UsblModel(const UsblConfig& config, std::uint32_t seed);
  // True when a fix is due at `time` (every period_min..period_max s); schedules the next.
  bool due(double time);
  // The fix, or false for a dropout / silence. Each call interrogates the world's transponders in
  // turn (one per cycle, as a USBL does), the sentence carrying that transponder's id.
  // `truth_relative` receives the error-free transponder position (X starboard, Y forward, depth
  // down) for tests.
  bool fix(const Truth& truth, const LakeWorld& world, const FaultSet& faults,
           endurance_driver::protocol::psimssb::UsblFix* fix,
           Eigen::Vector3d* truth_relative = nullptr);
  double horizontalSigma(double range) const {
    return config_.horizontal_sigma_base + config_.horizontal_sigma_factor * range;
  }
  // The processing delay of the fix just made [s]: it is sent that long after its time of
  // validity (the time its sentence carries).
  double deliveryDelay();
  // The transceiver's output queue: a sentence made at `made_at` [s] leaves after a processing
  // delay (deliveryDelay()); sentencesDue returns, in order, those whose send time has come.
  void queue(double made_at, std::string sentence);
  std::vector<std::string> sentencesDue(double time);

 private:
  UsblConfig config_;
  std::mt19937 rng_;
  std::mt19937 delay_rng_;
  std::deque<std::pair<double, std::string>> pending_;  // (send time [s], sentence)
  double next_time_ = -1.0;
  std::size_t next_transponder_ = 0;
};

// PA500 altimeter on the sonde: range from the sonde to the bottom, or no echo.
class AltimeterModel {
 public:
  AltimeterModel(const AltimeterConfig& config, std::uint32_t seed);
  // Returns the range [m] printed (NaN = no echo) for a sonde whose pressure port is at
  // `sonde_position` (map); the range is measured from the face, offset_below_sonde lower.
  double range(const Eigen::Vector3d& sonde_position, const LakeWorld& world,
               const FaultSet& faults);
  const AltimeterConfig& config() const { return config_; }

 private:
  AltimeterConfig config_;
  std::mt19937 rng_;
};

// Sonde records: the water column at the sonde's depth plus instrument noise.
class SondeModel {
 public:
  SondeModel(const SondeConfig& config, std::uint32_t seed);
  endurance_driver::protocol::sonde::SondeSample sample(double time,
                                                        const Eigen::Vector3d& sonde_position,
                                                        const LakeWorld& world);
  std::string encode(double time, const Eigen::Vector3d& sonde_position, const LakeWorld& world);
  const endurance_driver::protocol::sonde::SondeFormat& format() const { return format_; }

 private:
  SondeConfig config_;
  endurance_driver::protocol::sonde::SondeFormat format_;
  std::mt19937 rng_;
};

// Copley servo drive of the sonde winch: answers the ASCII commands (get/set registers,
// trajectory) and moves the drum in velocity mode (desired state 11) or along a trapezoidal
// position move (desired state 21, started by "t 1").
class SpoolerModel {
 public:
  explicit SpoolerModel(const SpoolerConfig& config);
  // Feeds bytes from the host; returns the reply bytes (one reply per command line).
  std::string handle(const std::uint8_t* data, std::size_t n);
  void step(double dt);
  // Steps the drive from the instant of the previous call to `time` [s, sim clock] in sub-steps
  // of kMaxStep: the interval is what the sim really advanced, however late the caller runs (at a
  // real-time factor of 0 or 100, a few ms of wall clock are seconds of sim time, which the drive
  // keeps running through). The first call only sets the clock. A clock that goes back (the
  // simulator restarted) or leaps further than kMaxGap is a jump, not motion: the drive does not
  // move and restarts from `time`. Returns the length of a forward jump [s], else 0.
  double advanceTo(double time);
  static constexpr double kMaxStep = 0.01;  // [s]
  static constexpr double kMaxGap = 60.0;   // [s]
  double payout() const;                    // [m] cable paid out, >= 0
  // False while the sonde rests on the floor: the motor current drops to unloaded_current.
  void setCableLoaded(bool loaded) { loaded_ = loaded; }
  double current() const;  // [A] what the drive reports
  std::int64_t positionCounts() const { return static_cast<std::int64_t>(std::llround(position_)); }

 private:
  std::string reply(const std::string& line);

  SpoolerConfig config_;
  std::string line_;
  double position_ = 0.0;  // [counts]
  double velocity_ = 0.0;  // [counts/s] actual
  std::int64_t desired_state_ = 0;
  double programmed_velocity_ = 0.0;  // [counts/s]
  double target_ = 0.0;               // [counts]
  double move_velocity_ = 0.0;        // [counts/s] trajectory max velocity
  double move_accel_ = 0.0;           // [counts/s^2]
  bool moving_ = false;
  bool loaded_ = true;
  bool have_time_ = false;
  double time_ = 0.0;  // [s] sim instant the drive has been stepped to
};

// Where the sonde hangs: `offset` below the hull bottom plus the cable paid out, never below the
// lake bottom (the cable goes slack when the sonde sits on the sediment).
Eigen::Vector3d sondePosition(const VehicleState& state, double hull_height, double offset,
                              double payout = 0.0, const LakeWorld* world = nullptr);

// The hanging sonde against the lake floor, for the instruments and the simulator's truth.
struct SondeHang {
  Eigen::Vector3d port = Eigen::Vector3d::Zero();  // [m] map, pressure port (what the sonde reads)
  Eigen::Vector3d face = Eigen::Vector3d::Zero();  // [m] map, altimeter face: the lowest point
  double height = 0.0;     // [m] face above the bottom straight below it, >= 0
  bool on_bottom = false;  // the face touches the floor (the cable is as long as the water or more)
  double slack = 0.0;      // [m] cable paid out beyond the point where the sonde touched, >= 0
};

// Cable straight down from `offset_below_hull` under the hull bottom, plus the payout; the sonde
// stops with its face on the floor and the rest of the cable lies slack.
SondeHang hangSonde(const VehicleState& state, double hull_height, double offset_below_hull,
                    double face_below_port, double payout, const LakeWorld& world);

// ------------------------------------------------------------------------------------ sonar
// What a sonar ray meets first.
enum class SonarSurface { kNone, kBottom, kIce, kGlacier };
struct SonarHit {
  double range = std::numeric_limits<double>::infinity();  // [m] along the ray; inf: nothing
  SonarSurface surface = SonarSurface::kNone;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, map, pointing into the water
  double incidence = 0.0;                             // [rad] between -ray and normal
};

// Ping360 head: answers transducer commands with device_data pings computed from the world.
// Each ping: the head slews to the commanded angle (2.4 s per turn), transmits, listens for the
// window's two-way travel time (number_of_samples x sample_period), then sends the frame at the
// configured baud; the reply leaves when all of that has elapsed on the sim clock. The geometry is
// sampled at the transmit instant (the pose then), which is the driver's time of validity.
// An echo lands at the sample of its two-way travel time through the lake's water column
// (WaterColumn's sound speed at each depth along the ray: 1404 m/s in the fresh lens above West
// Lake Bonney's halocline, 1512 m/s at 20 m, 1582 m/s at 40 m), as on the instrument, which
// measures time; the range is the host's: time x the sound speed it assumes / 2 (the driver's
// `sound_speed`). Rays are straight (refraction at the halocline is left out).
class SonarModel {
 public:
  SonarModel(const SonarConfig& config, std::uint32_t seed);

  // Bytes from the host at sim time `now` [s]: transducer commands are queued (a command while a
  // ping is under way waits for it, as on the half-duplex link); general_request
  // device_information and motor_off are answered at once (returned).
  std::vector<std::uint8_t> handle(const std::uint8_t* data, std::size_t n, double now);
  // Advances to sim time `now` with the vehicle's `state` (the latest truth): a queued ping whose
  // transmit instant has passed is computed; a ping whose reply time has passed is returned.
  std::vector<std::uint8_t> advance(double now, const VehicleState& state, const LakeWorld& world,
                                    const FaultSet& faults);
  bool busy() const { return !queue_.empty(); }

  // One ping for a command from a pose (no timing).
  endurance_driver::protocol::ping360::DeviceData ping(
      const endurance_driver::protocol::ping360::Transducer& command, const VehicleState& state,
      const LakeWorld& world, const FaultSet& faults);

  // sonar_link in map for a vehicle state.
  Eigen::Isometry3d sonarPose(const VehicleState& state) const;
  // Unit ray in sonar_link for a head angle [rad] about z, offset `along` [rad] in the scan
  // plane and `across` [rad] out of it (towards +z).
  static Eigen::Vector3d rayInSonar(double angle, double along, double across);

  // First surface along a ray (unit `direction`, map) from `origin` within `max_range` [m]:
  // marched in 5 cm steps (never more than that inside the water, so no wall thicker than
  // 5 cm is skipped) and refined by bisection to 5 mm. Rays that leave the water through the
  // melt hole (above the water line) return nothing.
  static SonarHit castRay(const LakeWorld& world, const Eigen::Vector3d& origin,
                          const Eigen::Vector3d& direction, double max_range);

  // [s] two-way travel time of sound over `range` [m] along the unit `direction` from `origin`
  // through the world's water column (straight ray, the sound speed at each depth, midpoint rule
  // in steps of at most 0.25 m).
  static double twoWayTime(const LakeWorld& world, const Eigen::Vector3d& origin,
                           const Eigen::Vector3d& direction, double range);

  // [s] timing of one ping (see the class comment).
  double slewSeconds(int from_angle, int to_angle) const;
  static double windowSeconds(const endurance_driver::protocol::ping360::Transducer& c);
  double transferSeconds(std::size_t bytes) const { return 10.0 * bytes / config_.baud; }

  const SonarConfig& config() const { return config_; }

 private:
  struct Pending {
    endurance_driver::protocol::ping360::Transducer command;
    double transmit = 0.0;  // [s] sim
    double ready = 0.0;     // [s] sim
    bool scheduled = false;
    bool computed = false;
    std::vector<std::uint8_t> reply;
  };
  void schedule(double now);

  SonarConfig config_;
  std::mt19937 rng_;
  endurance_driver::protocol::ping360::Ping360Parser parser_;
  std::deque<Pending> queue_;
  int head_angle_ = 0;       // [grad] where the head is
  double free_at_ = -1e300;  // [s] sim: the end of the ping under way
};

}  // namespace emulators
}  // namespace endurance_sim
