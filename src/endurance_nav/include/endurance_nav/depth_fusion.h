// Depth from two pressure sensors, cross-checked so that a failing sensor is flagged and not used.
//
// Each reading is converted to depth through the WaterColumn and then to the base_link origin's z
// with the sensor's lever arm rotated by the vehicle attitude (z_base = -depth - (R r).z). A sensor
// is flagged, and its readings withheld from the filter, when
//  - range:     the pressure is not finite or outside [min_pressure, max_pressure];
//  - jump:      its z moved more than jump_threshold + max_vertical_speed * dt since its last good
//               reading;
//  - stuck:     its raw pressure varied by less than stuck_epsilon over stuck_window while the
//  other
//               sensor (or the filter's predicted z) moved by more than stuck_motion;
//  - disagree:  both sensors are fresh and their base_link z differ by more than
//               disagreement_bound; the one further from the filter's prediction is flagged (the
//               prediction comes from DVL/accelerometer velocity, independent of the pressures).
// A flagged sensor returns to use after recovery_time of continuous agreement with the other
// sensor (or with the prediction when it is alone).
#pragma once

#include "endurance_nav/types.h"
#include "endurance_nav/water_density.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <deque>
#include <limits>
#include <optional>

namespace endurance_nav {

struct DepthFusionConfig {
  std::array<Eigen::Vector3d, 2> lever_arm{
      {Eigen::Vector3d(0.5, 0.0, 0.0), Eigen::Vector3d(-0.5, 0.0, 0.0)}};  // [m] in base_link
  double sigma = 0.02;              // [m] 1-sigma depth noise of one sensor
  double min_pressure = 80000.0;    // [Pa] plausible absolute pressure range
  double max_pressure = 1500000.0;  // [Pa]
  double max_vertical_speed = 1.5;  // [m/s] vehicle limit used by the jump test
  double jump_threshold = 0.3;      // [m]
  double stuck_window = 5.0;        // [s]
  double stuck_epsilon = 0.5;       // [Pa] (~0.05 mm of water)
  double stuck_motion = 0.2;        // [m]
  double disagreement_bound = 0.3;  // [m] between the two sensors' base_link z
  double fresh_time = 1.0;          // [s] a reading this recent counts for the disagreement test
  double recovery_time = 10.0;      // [s]

  /// Throws std::invalid_argument naming the field and its allowed range.
  void validate() const;
};

/// A depth measurement of the base_link origin for the filter.
struct DepthMeasurement {
  double z = 0.0;         // [m] base_link z in map (negative below the water line)
  double variance = 0.0;  // [m^2]
};

class DepthFusion {
 public:
  DepthFusion(const DepthFusionConfig& config, const WaterColumn& column);

  /// Checks one reading. `attitude` is base_link in map at the reading's time; `predicted_z` [m]
  /// is the filter's current z (NaN when not initialised). Returns the measurement to fuse, or
  /// nothing when the sensor is flagged.
  std::optional<DepthMeasurement> addSample(const PressureSample& sample,
                                            const Eigen::Quaterniond& attitude, double predicted_z);

  DepthFault fault(int sensor) const { return sensors_.at(static_cast<std::size_t>(sensor)).fault; }
  /// [m] last base_link z computed from sensor (NaN if none).
  double lastZ(int sensor) const { return sensors_.at(static_cast<std::size_t>(sensor)).last_z; }

 private:
  struct RawReading {
    double stamp;
    double pressure;
    double z;
  };
  struct SensorState {
    DepthFault fault = DepthFault::kNoData;
    double last_z = std::numeric_limits<double>::quiet_NaN();  // latest computed z, good or not
    double last_stamp = -1e300;
    double good_z = std::numeric_limits<double>::quiet_NaN();  // last z that passed the jump test
    double good_stamp = -1e300;
    double agree_since = -1.0;  // [s] start of continuous agreement while flagged
    std::deque<RawReading> window;
  };

  bool isStuck(const SensorState& self, const SensorState& other, double predicted_z_motion) const;

  DepthFusionConfig config_;
  WaterColumn column_;
  std::array<SensorState, 2> sensors_;
  std::deque<std::pair<double, double>> predicted_history_;  // (stamp, predicted z)
};

}  // namespace endurance_nav
