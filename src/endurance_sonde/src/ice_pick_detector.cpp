#include "endurance_sonde/ice_pick_detector.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "endurance_common/params.h"

namespace endurance_sonde {

std::string validateIcePickConfig(const IcePickConfig& c) {
  return endurance_common::firstViolation(
      {
          {"max_vertical_speed", c.max_vertical_speed, 1e-3, 1.0, "m/s"},
          {"max_horizontal_speed", c.max_horizontal_speed, 1e-3, 1.0, "m/s"},
          {"timeout", c.timeout, 0.05, 60.0, "s"},
      },
      "ice-pick parameter ");
}

const char* toString(IcePickReason reason) {
  switch (reason) {
    case IcePickReason::RESTING:
      return "RESTING";
    case IcePickReason::NO_STATE:
      return "NO_STATE";
    case IcePickReason::STALE:
      return "STALE";
    case IcePickReason::INVALID:
      return "INVALID";
    case IcePickReason::VERTICAL:
      return "VERTICAL";
    case IcePickReason::HORIZONTAL:
      return "HORIZONTAL";
  }
  return "UNKNOWN";
}

IcePickDetector::IcePickDetector(const IcePickConfig& config) : config_(config) {
  const std::string error = validateIcePickConfig(config_);
  if (!error.empty()) throw std::invalid_argument(error);
}

void IcePickDetector::update(const VehicleMotion& motion) {
  latest_ = motion;
  have_state_ = true;
}

IcePickDecision IcePickDetector::decide(double now) const {
  return decideAtAge(now - latest_.stamp);
}

IcePickDecision IcePickDetector::decideAtAge(double age) const {
  IcePickDecision d;
  std::ostringstream os;
  os.precision(3);
  if (!have_state_) {
    d.reason = IcePickReason::NO_STATE;
    os << "no vehicle motion state yet";
  } else if (age > config_.timeout) {
    d.reason = IcePickReason::STALE;
    os << "vehicle motion state " << age << " s old (timeout " << config_.timeout << " s)";
  } else if (!std::isfinite(latest_.depth_rate) || !std::isfinite(latest_.horizontal_speed)) {
    d.reason = IcePickReason::INVALID;
    os << "vehicle speed not finite";
  } else if (std::fabs(latest_.depth_rate) > config_.max_vertical_speed) {
    d.reason = IcePickReason::VERTICAL;
    os << "vehicle " << (latest_.depth_rate > 0.0 ? "sinking" : "rising") << " at "
       << std::fabs(latest_.depth_rate) << " m/s (limit " << config_.max_vertical_speed << " m/s)";
  } else if (latest_.horizontal_speed > config_.max_horizontal_speed) {
    d.reason = IcePickReason::HORIZONTAL;
    os << "vehicle drifting at " << latest_.horizontal_speed << " m/s (limit "
       << config_.max_horizontal_speed << " m/s)";
  } else {
    d.resting = true;
    d.reason = IcePickReason::RESTING;
    os << "resting against the ice";
  }
  d.message = os.str();
  return d;
}

}  // namespace endurance_sonde
