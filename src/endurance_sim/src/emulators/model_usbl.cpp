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

// ------------------------------------------------------------------------------------ USBL
// The delays draw from their own generator, so the fixes' errors stay those of the seed.
UsblModel::UsblModel(const UsblConfig& config, std::uint32_t seed)
    : config_(config), rng_(seed), delay_rng_(seed ^ 0x9e3779b9u) {}

bool UsblModel::due(double time) {
  if (next_time_ < 0.0) {
    next_time_ = time + config_.period_min;
  }
  if (time + 1e-9 < next_time_) {
    return false;
  }
  next_time_ =
      time + std::uniform_real_distribution<double>(config_.period_min, config_.period_max)(rng_);
  return true;
}

double UsblModel::deliveryDelay() {
  if (config_.delay_max <= config_.delay_min) {
    return config_.delay_min;
  }
  return std::uniform_real_distribution<double>(config_.delay_min, config_.delay_max)(delay_rng_);
}

void UsblModel::queue(double made_at, std::string sentence) {
  const double send = made_at + deliveryDelay();
  // Delays are drawn independently; the transceiver still sends in the order it made the fixes.
  pending_.emplace_back(pending_.empty() ? send : std::max(send, pending_.back().first),
                        std::move(sentence));
}

std::vector<std::string> UsblModel::sentencesDue(double time) {
  std::vector<std::string> due;
  while (!pending_.empty() && pending_.front().first <= time + 1e-9) {
    due.push_back(std::move(pending_.front().second));
    pending_.pop_front();
  }
  return due;
}

bool UsblModel::fix(const Truth& truth, const LakeWorld& world, const FaultSet& faults,
                    psimssb::UsblFix* out, Eigen::Vector3d* truth_relative) {
  const auto& transponders = world.transponders();
  const UsblTransponder& transponder = transponders[next_transponder_++ % transponders.size()];
  if (faults.active(Fault::kUsblSilence) || chance(rng_, config_.dropout)) {
    return false;
  }
  const VehicleState& st = truth.state;
  const Eigen::Vector3d head = st.position + st.orientation * config_.mount;
  const Eigen::Vector3d d = transponder.position - head;  // map
  const double yaw = yawOf(st.orientation);
  const Eigen::Vector2d fwd(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d left(-std::sin(yaw), std::cos(yaw));
  // Heading-up Cartesian: X starboard, Y forward, depth positive down.
  Eigen::Vector3d rel(-d.head<2>().dot(left), d.head<2>().dot(fwd), -d.z());
  if (truth_relative != nullptr) {
    *truth_relative = rel;
  }
  const double range = d.norm();
  const double sigma_h = horizontalSigma(range);
  rel.x() += gauss(rng_, sigma_h);
  rel.y() += gauss(rng_, sigma_h);
  rel.z() += gauss(rng_, config_.vertical_sigma);
  // Multipath near the lake margins and the glacier face: the reflected path arrives from the
  // wall's side; its offset depends on how the transceiver faces the wall.
  const double glacier = world.glacierSignedDistance(head.x(), head.y());
  const bool shallow = world.depthAt(head.x(), head.y()) < config_.multipath_depth;
  const bool near_glacier = glacier < config_.multipath_glacier_distance;
  if (faults.active(Fault::kUsblMultipath) || shallow || near_glacier) {
    Eigen::Vector2d wall_normal(1.0, 0.0);  // map, pointing away from the wall
    if (near_glacier) {
      world.glacierSignedDistance(head.x(), head.y(), &wall_normal);
    } else {
      const Eigen::Vector2d g = world.depthGradientAt(head.x(), head.y());
      if (g.norm() > 1e-9) {
        wall_normal = g.normalized();  // towards deeper water, away from the shore
      }
    }
    const double facing = std::cos(std::atan2(wall_normal.y(), wall_normal.x()) - yaw);
    const double magnitude = config_.multipath_offset * (0.5 + 0.5 * std::abs(facing));
    const Eigen::Vector2d offset_map = -magnitude * wall_normal;  // pulled towards the wall
    rel.x() += -offset_map.dot(left);
    rel.y() += offset_map.dot(fwd);
  }
  out->has_time = true;
  out->utc_time_of_day = std::fmod(kInstrumentEpoch + truth.time, 86400.0);
  out->transponder = transponder.id;
  out->status_ok = true;
  out->error_code.clear();
  out->coord_system = 'C';
  out->orientation = 'H';
  out->filter = 'M';
  out->x = rel.x();
  out->y = rel.y();
  out->depth = rel.z();
  out->expected_accuracy = config_.expected_accuracy ? sigma_h : kNaN;
  out->add_info = 'N';
  out->add1 = kNaN;
  out->add2 = kNaN;
  return true;
}

}  // namespace emulators
}  // namespace endurance_sim
