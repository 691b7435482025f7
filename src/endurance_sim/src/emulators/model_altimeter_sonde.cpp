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

// ------------------------------------------------------------------------------- altimeter
AltimeterModel::AltimeterModel(const AltimeterConfig& config, std::uint32_t seed)
    : config_(config), rng_(seed) {}

double AltimeterModel::range(const Eigen::Vector3d& sonde_position, const LakeWorld& world,
                             const FaultSet& faults) {
  const double bottom_depth = world.depthAt(sonde_position.x(), sonde_position.y());
  const double r = sonde_position.z() - config_.offset_below_sonde -
                   world.bottomZ(sonde_position.x(), sonde_position.y());
  const bool soft = bottom_depth > config_.soft_bottom_depth;
  if (faults.active(Fault::kAltimeterDropout) || r > config_.max_range || r < 0.0 ||
      (soft && chance(rng_, config_.soft_bottom_dropout))) {
    return kNaN;
  }
  return std::max(0.0, r + gauss(rng_, config_.noise));
}

// ----------------------------------------------------------------------------------- sonde
SondeModel::SondeModel(const SondeConfig& config, std::uint32_t seed)
    : config_(config), format_(sonde::SondeFormat::fromSpec(config.columns)), rng_(seed) {}

sonde::SondeSample SondeModel::sample(double time, const Eigen::Vector3d& sonde_position,
                                      const LakeWorld& world) {
  const WaterProperties w = world.waterAt(-sonde_position.z());
  sonde::SondeSample s;
  s.has_time = true;
  s.time = std::floor(kInstrumentEpoch + time);  // the sonde's clock prints whole seconds
  s.depth = w.depth;
  s.conductivity = w.conductivity + gauss(rng_, config_.conductivity_noise);
  s.temperature = w.temperature + gauss(rng_, config_.temperature_noise);
  s.pressure = w.pressure + gauss(rng_, config_.pressure_noise);
  s.ph = w.ph + gauss(rng_, config_.ph_noise);
  s.orp = w.orp / 1000.0 + gauss(rng_, config_.orp_noise);  // [V]
  s.chlorophyll = std::max(0.0, w.chlorophyll + gauss(rng_, config_.chlorophyll_noise));
  s.turbidity = std::max(0.0, w.turbidity + gauss(rng_, config_.turbidity_noise));
  s.cdom = std::max(0.0, w.cdom + gauss(rng_, config_.cdom_noise));
  s.ambient_light = std::max(0.0, w.par + gauss(rng_, config_.light_noise));
  s.salinity = w.salinity;
  return s;
}

std::string SondeModel::encode(double time, const Eigen::Vector3d& sonde_position,
                               const LakeWorld& world) {
  return sonde::encode(sample(time, sonde_position, world), format_);
}

Eigen::Vector3d sondePosition(const VehicleState& state, double hull_height, double offset,
                              double payout, const LakeWorld* world) {
  Eigen::Vector3d p =
      state.position - Eigen::Vector3d(0.0, 0.0, 0.5 * hull_height + offset + payout);
  if (world != nullptr) {
    p.z() = std::max(p.z(), world->bottomZ(p.x(), p.y()));
  }
  return p;
}

SondeHang hangSonde(const VehicleState& state, double hull_height, double offset_below_hull,
                    double face_below_port, double payout, const LakeWorld& world) {
  SondeHang h;
  h.port = sondePosition(state, hull_height, offset_below_hull, payout);
  const double bottom = world.bottomZ(h.port.x(), h.port.y());
  const double free_face = h.port.z() - face_below_port;  // where the cable alone would put it
  if (free_face <= bottom) {
    h.on_bottom = true;
    h.slack = bottom - free_face;
    h.port.z() = bottom + face_below_port;
  }
  h.face = h.port - Eigen::Vector3d(0.0, 0.0, face_below_port);
  h.height = std::max(0.0, h.face.z() - bottom);
  return h;
}

}  // namespace emulators
}  // namespace endurance_sim
