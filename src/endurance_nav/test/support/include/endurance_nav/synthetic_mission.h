// Synthetic sensor streams from a truth trajectory, for the core's tests and its Monte-Carlo
// bench. This is a core-level model (it feeds the filter's plain structs directly); the full
// system version of these missions runs through endurance_sim's device emulators and the drivers.
//
// Truth: a hovering vehicle follows waypoints at `speed` with a turn-rate limit, small roll/pitch
// oscillations and a slow depth oscillation, and hovers `end_hover` seconds at the last waypoint.
// Errors (per seed): DVL scale factor N(0, dvl_scale_sigma) and white noise; AHRS heading bias
// N(0, heading_bias_sigma) with a random walk and white noise, roll/pitch noise; accelerometer
// bias and noise; pressure noise; USBL horizontal error N(0, (0.9 + 0.019 r)^2) per axis, a
// garbage vertical component, a latency so fixes arrive after newer AHRS data (and sometimes out
// of order); multipath: mirror images across reflector segments (glacier face) within
// `mirror_influence`, and per-zone constant offsets inside margin polygons.
#pragma once

#include "endurance_nav/nav_filter.h"
#include "endurance_nav/types.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <queue>
#include <random>
#include <utility>
#include <vector>

namespace endurance_nav {

struct SensorErrorModel {
  double dvl_scale_sigma = 0.003;                              // [-]
  double dvl_noise = 0.01;                                     // [m/s] per axis, white
  double heading_bias_sigma = 0.2 * 3.14159265358979 / 180.0;  // [rad]
  double heading_walk = 2e-3 * 3.14159265358979 / 180.0;       // [rad/sqrt(s)]
  double heading_noise = 0.05 * 3.14159265358979 / 180.0;      // [rad] white
  double tilt_noise = 0.02 * 3.14159265358979 / 180.0;         // [rad] white
  double accel_bias_sigma = 0.005;                             // [m/s^2]
  double accel_noise = 0.03;                                   // [m/s^2] per sample
  double gyro_noise = 0.002;                                   // [rad/s] per sample
  double depth_noise = 0.01;                                   // [m]
  double usbl_sigma_constant = 0.9;                            // [m]
  double usbl_sigma_per_range = 0.019;                         // [-]
  double usbl_vertical_noise = 3.0;                            // [m] the waveguide makes it useless
  double usbl_latency = 1.5;                                   // [s] mean, uniform +/- 1 s
};

struct MultipathModel {
  std::vector<Reflector> mirrors;   // segments; `clearance` unused here
  double mirror_influence = 150.0;  // [m]
  double mirror_probability = 0.6;
  std::vector<NoTrustPolygon> offset_zones;
  double zone_offset_min = 5.0;   // [m]
  double zone_offset_max = 25.0;  // [m]
  double zone_probability = 0.7;
};

struct SyntheticConfig {
  std::vector<Eigen::Vector2d> waypoints;               // [m] map; the vehicle starts at the first
  double speed = 0.5;                                   // [m/s]
  double depth = 5.0;                                   // [m] transit depth
  double depth_oscillation = 0.2;                       // [m] amplitude
  double max_yaw_rate = 0.05;                           // [rad/s]
  double imu_rate = 50.0;                               // [Hz]
  double dvl_rate = 4.0;                                // [Hz]
  double pressure_rate = 2.0;                           // [Hz] per sensor
  double usbl_period = 3.0;                             // [s]; <= 0 disables USBL
  double end_hover = 30.0;                              // [s]
  double max_duration = 20000.0;                        // [s]
  std::vector<std::pair<double, double>> dvl_dropouts;  // [s] [start, end) from mission start
  SensorErrorModel errors;
  MultipathModel multipath;
  bool noise_free = false;  // all errors zero (geometry tests)
  // Mounting, matching the filter's configuration.
  UsblConfig usbl;
  DvlConfig dvl;
  DepthFusionConfig depth_sensors;
  WaterColumn water;
  std::uint64_t seed = 1;
};

struct TruthSample {
  double stamp = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  double distance = 0.0;  // [m] horizontal path length so far
};

struct SyntheticEvent {
  enum class Type { kImu, kDvl, kPressure, kUsbl };
  Type type = Type::kImu;
  double delivery = 0.0;  // [s] when the filter receives it
  ImuSample imu;
  DvlSample dvl;
  PressureSample pressure;
  UsblFix usbl;
  bool multipath = false;  // the fix carries a multipath error
};

class SyntheticMission {
 public:
  explicit SyntheticMission(const SyntheticConfig& config);

  /// Next event in delivery order; false when the mission is over. `truth` is the truth at the
  /// latest simulated time.
  bool next(SyntheticEvent* event);
  const TruthSample& truth() const { return truth_; }
  bool finished() const { return finished_ && queue_.empty(); }

 private:
  struct Later {
    bool operator()(const SyntheticEvent& a, const SyntheticEvent& b) const {
      return a.delivery > b.delivery;
    }
  };
  void step();
  double gauss(double sigma);
  bool inDropout(double t) const;
  Eigen::Vector2d multipathError(const Eigen::Vector2d& xy, bool* active);

  SyntheticConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::priority_queue<SyntheticEvent, std::vector<SyntheticEvent>, Later> queue_;
  TruthSample truth_;
  double yaw_ = 0.0;
  double surge_ = 0.0;
  std::size_t target_ = 1;
  double hover_since_ = -1.0;
  bool finished_ = false;
  double next_dvl_ = 0.0, next_pressure_ = 0.0, next_usbl_ = 0.0;
  int pressure_toggle_ = 0;
  // Per-seed errors.
  double dvl_scale_ = 0.0;
  double heading_bias_ = 0.0;
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> zone_offsets_;
};

}  // namespace endurance_nav
