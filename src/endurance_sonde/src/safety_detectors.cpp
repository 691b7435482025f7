#include "endurance_sonde/safety_detectors.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "endurance_sonde/profiler.h"

namespace endurance_sonde {

bool Persistence::update(double t, bool condition) {
  if (!condition) {
    since_ = -1.0;
    return false;
  }
  if (since_ < 0.0) since_ = t;
  if (t - since_ >= duration_) {
    since_ = -1.0;
    return true;
  }
  return false;
}

std::string spoolerProblem(const SpoolerInput& s) {
  if (s.fault) return "spooler reports a fault: winch stopped";
  if (!s.valid) return "spooler state invalid";
  return "";
}

std::string describeIcePick(const IcePickInput& ice_pick) {
  const std::string state = ice_pick.state.empty() ? "(unnamed state)" : ice_pick.state;
  return ice_pick.reason.empty() ? state : state + " (" + ice_pick.reason + ")";
}

VehicleCheck checkVehicleOnIcePick(const VehicleInput& v, const IcePickInput& ice_pick, double t,
                                   double timeout) {
  VehicleCheck c;
  std::ostringstream os;
  os.precision(3);
  if (!ice_pick.valid) {
    c.status = VehicleStatus::NO_ICE_PICK;
    os << "no ice-pick state received";
  } else if (t - ice_pick.stamp > timeout) {
    c.status = VehicleStatus::ICE_PICK_STALE;
    os << "ice-pick state " << t - ice_pick.stamp << " s old (timeout " << timeout << " s): last "
       << describeIcePick(ice_pick);
  } else if (!ice_pick.settled) {
    c.status = VehicleStatus::NOT_SETTLED;
    os << describeIcePick(ice_pick);
  } else if (!v.valid) {
    c.status = VehicleStatus::NO_DEPTH;
    os << "no valid vehicle depth";
  } else if (t - v.stamp > timeout) {
    c.status = VehicleStatus::DEPTH_STALE;
    os << "vehicle depth " << t - v.stamp << " s old (timeout " << timeout << " s)";
  } else {
    c.status = VehicleStatus::ICE_PICKED;
    os << describeIcePick(ice_pick);
  }
  c.message = os.str();
  return c;
}

double TensionFilter::update(double raw_tension, double dt) {
  if (!initialised_) {
    tension_ = raw_tension;
    initialised_ = true;
  } else {
    const double alpha = filter_time_ > 0.0 ? std::min(1.0, dt / filter_time_) : 1.0;
    tension_ += alpha * (raw_tension - tension_);
  }
  return tension_;
}

const char* describe(StallCause cause) {
  switch (cause) {
    case StallCause::OVERLOAD:
      return "cable tension above the overload limit";
    case StallCause::FOLLOWING_ERROR:
      return "winch following error above the limit";
    case StallCause::NONE:
      break;
  }
  return "no stall";
}

StallCause StallDetector::update(double t, double following_error, double tension) {
  const bool overload = tension > config_.overload_tension;
  const bool stalled = timer_.update(t, following_error > config_.max_following_error || overload);
  if (!stalled) return StallCause::NONE;
  return overload ? StallCause::OVERLOAD : StallCause::FOLLOWING_ERROR;
}

bool SlackDetector::update(double t, bool paying_out, double payout, double tension) {
  return timer_.update(
      t, paying_out && payout > config_.min_payout && tension < config_.slack_tension);
}

bool estimateLost(EstimatorState state) {
  return state == EstimatorState::LOST || state == EstimatorState::UNINITIALIZED;
}

EstimateStatus LostEstimateDetector::update(double t, EstimatorState state) {
  if (!estimateLost(state)) {
    since_ = -1.0;
    return EstimateStatus::USABLE;
  }
  if (since_ < 0.0) since_ = t;
  return t - since_ > lost_timeout_ ? EstimateStatus::LOST_TOO_LONG : EstimateStatus::LOST;
}

double hardPayoutLimit(const PayoutLimitConfig& c, const HeightEstimate& e, double payout) {
  if (estimateLost(e.state)) return std::min(c.cable_limit, payout);
  const double bottom_limit =
      payout + e.height - c.min_clearance - c.clearance_sigmas * e.height_sigma;
  return std::min(c.cable_limit, bottom_limit);
}

bool castTimeExceeded(double t, double start, double max_cast_time) {
  return t - start > max_cast_time;
}

}  // namespace endurance_sonde
