#include "endurance_sim/emulators/device_models.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "model_util.h"

namespace endurance_sim {
namespace emulators {

// ----------------------------------------------------------------------------------- depth
DepthModel::DepthModel(const DepthConfig& config, std::size_t sensor, std::uint32_t seed)
    : config_(config),
      sensor_(config.sensors.at(sensor)),
      unit_(*paro::unitFromName(config.unit)),
      rng_(seed) {}

paro::PressureSample DepthModel::sample(const Truth& truth, const LakeWorld& world) {
  const Eigen::Vector3d p = truth.state.position + truth.state.orientation * sensor_.mount;
  const double depth = -p.z() + gauss(rng_, config_.noise);
  const WaterProperties w = world.waterAt(depth);
  // 6 mm resolution: the pressure is quantised to what one resolution step of fresh water
  // weighs (a fixed step, as an instrument's counter resolution is).
  const double step = 1000.0 * world.gravity() * config_.resolution;  // [Pa]
  const double pressure = std::round(w.pressure / step) * step;
  paro::PressureSample s;
  s.destination = 0;
  s.source = sensor_.address;
  s.unit = unit_;
  s.value = pressure / paro::pascalsPer(unit_);
  s.pressure = pressure;
  return s;
}

std::string DepthModel::encode(const Truth& truth, const LakeWorld& world) {
  return paro::encodeReply(sample(truth, world), 6, false);
}

}  // namespace emulators
}  // namespace endurance_sim
