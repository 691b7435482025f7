// Shared by the device models' files (src/emulators/model_*.cpp, emulator_config.cpp): the
// protocols' namespaces, the instruments' clock epoch and the random helpers. Internal header.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "endurance_sim/emulators/device_models.h"
#include "endurance_sim/yaml_field.h"

namespace endurance_sim {
namespace emulators {

namespace mip = endurance_driver::protocol::mip;
namespace pd0 = endurance_driver::protocol::pd0;
namespace paro = endurance_driver::protocol::paro;
namespace psimssb = endurance_driver::protocol::psimssb;
namespace sonde = endurance_driver::protocol::sonde;
namespace copley = endurance_driver::protocol::copley;

// The instruments' clocks: sim time 0 is 2024-01-10 00:00:00 UTC (an Antarctic summer day).
constexpr double kInstrumentEpoch = 1704844800.0;  // [s] Unix time
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline double gauss(std::mt19937& rng, double sigma) {
  if (!(sigma > 0.0)) {
    return 0.0;
  }
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

inline bool chance(std::mt19937& rng, double p) {
  return p > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p;
}

inline int portField(const YamlField& f) { return static_cast<int>(f.asDouble(1024, 65535, "")); }

inline double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d fwd = q * Eigen::Vector3d::UnitX();
  return std::atan2(fwd.y(), fwd.x());
}

}  // namespace emulators
}  // namespace endurance_sim
