#include "endurance_nav/depth_fusion.h"

#include <endurance_common/params.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace endurance_nav {

using endurance_common::checkRange;

namespace {

template <typename T, typename F>
double spanOf(const std::deque<T>& window, F value) {
  if (window.empty()) return 0.0;
  double lo = value(window.front()), hi = lo;
  for (const auto& r : window) {
    lo = std::min(lo, value(r));
    hi = std::max(hi, value(r));
  }
  return hi - lo;
}

}  // namespace

void DepthFusionConfig::validate() const {
  for (const auto& arm : lever_arm) {
    if (!arm.allFinite() || arm.norm() > 10.0) {
      throw std::invalid_argument("depth fusion: lever_arm must be finite and within 10 m");
    }
  }
  checkRange("depth sigma", sigma, 1e-5, 1.0, "m");
  checkRange("depth min_pressure", min_pressure, 0.0, 1e7, "Pa");
  checkRange("depth max_pressure", max_pressure, min_pressure + 1.0, 1e8, "Pa");
  checkRange("depth max_vertical_speed", max_vertical_speed, 0.01, 10.0, "m/s");
  checkRange("depth jump_threshold", jump_threshold, 0.01, 100.0, "m");
  checkRange("depth stuck_window", stuck_window, 0.1, 600.0, "s");
  checkRange("depth stuck_epsilon", stuck_epsilon, 0.0, 1e4, "Pa");
  checkRange("depth stuck_motion", stuck_motion, 0.01, 100.0, "m");
  checkRange("depth disagreement_bound", disagreement_bound, 0.01, 100.0, "m");
  checkRange("depth fresh_time", fresh_time, 0.01, 60.0, "s");
  checkRange("depth recovery_time", recovery_time, 0.0, 3600.0, "s");
}

DepthFusion::DepthFusion(const DepthFusionConfig& config, const WaterColumn& column)
    : config_(config), column_(column) {
  config_.validate();
}

bool DepthFusion::isStuck(const SensorState& self, const SensorState& other,
                          double predicted_z_motion) const {
  if (self.window.size() < 3) return false;
  // Only judge over a (nearly) full window: a short span proves nothing.
  if (self.window.back().stamp - self.window.front().stamp < 0.8 * config_.stuck_window) {
    return false;
  }
  const double own_span = spanOf(self.window, [](const RawReading& r) { return r.pressure; });
  if (own_span > config_.stuck_epsilon) return false;
  // The other sensor's motion only counts while it is itself trusted (its jump is no motion).
  const double other_motion = other.fault == DepthFault::kNone
                                  ? spanOf(other.window, [](const RawReading& r) { return r.z; })
                                  : 0.0;
  return other_motion > config_.stuck_motion || predicted_z_motion > config_.stuck_motion;
}

std::optional<DepthMeasurement> DepthFusion::addSample(const PressureSample& sample,
                                                       const Eigen::Quaterniond& attitude,
                                                       double predicted_z) {
  if (sample.sensor < 0 || sample.sensor > 1 || !std::isfinite(sample.stamp)) return std::nullopt;
  SensorState& self = sensors_[static_cast<std::size_t>(sample.sensor)];
  SensorState& other = sensors_[static_cast<std::size_t>(1 - sample.sensor)];
  const double t = sample.stamp;

  if (!std::isfinite(sample.pressure) || sample.pressure < config_.min_pressure ||
      sample.pressure > config_.max_pressure) {
    self.fault = DepthFault::kRange;
    self.agree_since = -1.0;
    return std::nullopt;
  }
  const double depth = column_.depthFromPressure(sample.pressure);
  const Eigen::Vector3d arm_world =
      attitude * config_.lever_arm[static_cast<std::size_t>(sample.sensor)];
  const double z = -depth - arm_world.z();
  self.last_z = z;
  self.last_stamp = t;
  self.window.push_back({t, sample.pressure, z});
  while (!self.window.empty() && self.window.front().stamp < t - config_.stuck_window) {
    self.window.pop_front();
  }
  if (std::isfinite(predicted_z)) predicted_history_.emplace_back(t, predicted_z);
  while (!predicted_history_.empty() &&
         predicted_history_.front().first < t - config_.stuck_window) {
    predicted_history_.pop_front();
  }
  const double predicted_motion =
      spanOf(predicted_history_, [](const std::pair<double, double>& p) { return p.second; });

  DepthFault detected = DepthFault::kNone;
  if (std::isfinite(self.good_z)) {
    const double allowed =
        config_.jump_threshold + config_.max_vertical_speed * std::max(0.0, t - self.good_stamp);
    if (std::abs(z - self.good_z) > allowed) detected = DepthFault::kJump;
  }
  if (detected == DepthFault::kNone && isStuck(self, other, predicted_motion)) {
    detected = DepthFault::kStuck;
  }
  if (detected == DepthFault::kNone && other.fault != DepthFault::kRange &&
      t - other.last_stamp < config_.fresh_time && std::isfinite(other.last_z) &&
      std::abs(z - other.last_z) > config_.disagreement_bound) {
    // Two sensors cannot say which one failed; the prediction (DVL/accelerometer velocity
    // integrated since the last fused depth) breaks the tie. Without one, withhold both.
    if (!std::isfinite(predicted_z)) {
      detected = DepthFault::kDisagree;
      other.fault = DepthFault::kDisagree;
      other.agree_since = -1.0;
    } else if (std::abs(z - predicted_z) >= std::abs(other.last_z - predicted_z)) {
      detected = DepthFault::kDisagree;
    } else if (other.fault == DepthFault::kNone || other.fault == DepthFault::kNoData) {
      other.fault = DepthFault::kDisagree;
      other.agree_since = -1.0;
    }
  }

  if (detected != DepthFault::kJump) {
    self.good_z = z;
    self.good_stamp = t;
  }
  if (detected != DepthFault::kNone) {
    self.fault = detected;
    self.agree_since = -1.0;
    return std::nullopt;
  }
  if (self.fault == DepthFault::kNoData) {
    self.fault = DepthFault::kNone;
  } else if (self.fault != DepthFault::kNone) {
    if (self.agree_since < 0.0) self.agree_since = t;
    if (t - self.agree_since < config_.recovery_time) return std::nullopt;
    self.fault = DepthFault::kNone;
    self.agree_since = -1.0;
  }
  // Pressure noise maps to depth noise through the local density: use the configured sigma.
  return DepthMeasurement{z, config_.sigma * config_.sigma};
}

}  // namespace endurance_nav
