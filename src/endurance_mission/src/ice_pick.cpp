#include "endurance_mission/ice_pick.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "endurance_common/params.h"

namespace endurance_mission {

const char* toString(IcePickState s) {
  switch (s) {
    case IcePickState::IDLE:
      return "IDLE";
    case IcePickState::RISING:
      return "RISING";
    case IcePickState::CONTACT:
      return "CONTACT";
    case IcePickState::SETTLED:
      return "SETTLED";
    case IcePickState::FAILED:
      return "FAILED";
  }
  return "?";
}

void validate(const IcePickConfig& c) {
  using endurance_common::FieldCheck;
  const std::string error = endurance_common::firstViolation(
      {FieldCheck("contact_depth", c.contact_depth, 0.5, 50.0, "m"),
       FieldCheck("contact_tolerance", c.contact_tolerance, 0.1, 20.0, "m"),
       FieldCheck("min_rise", c.min_rise, 0.0, 20.0, "m"),
       FieldCheck("stop_rate", c.stop_rate, 1e-3, 1.0, "m/s"),
       FieldCheck("contact_time", c.contact_time, 0.1, 60.0, "s"),
       FieldCheck("settle_speed", c.settle_speed, 1e-3, 1.0, "m/s"),
       FieldCheck("settle_time", c.settle_time, 0.0, 600.0, "s"),
       FieldCheck("leave_rate", c.leave_rate, 1e-3, 1.0, "m/s"),
       FieldCheck("bump_accel", c.bump_accel, 0.01, 100.0, "m/s^2"),
       FieldCheck("timeout", c.timeout, 1.0, 3600.0, "s")},
      "ice-pick parameter ");
  if (!error.empty()) throw endurance_common::ParamError("", error);
  if (c.leave_rate <= c.stop_rate) {
    throw endurance_common::ParamError("leave_rate",
                                       "ice-pick parameter leave_rate must exceed stop_rate");
  }
}

IcePickDetector::IcePickDetector(const IcePickConfig& config) : c_(config) { validate(c_); }

void IcePickDetector::enter(IcePickState s, double t, std::string reason) {
  state_ = s;
  entered_ = t;
  reason_ = std::move(reason);
}

void IcePickDetector::start(double t) {
  started_ = t;
  last_t_ = t;
  stopped_since_ = still_since_ = -1.0;
  bump_ = false;
  have_start_depth_ = false;
  enter(IcePickState::RISING, t, "vertical thrusters idle: floating up");
}

void IcePickDetector::stop() { enter(IcePickState::IDLE, last_t_, "stopped"); }

IcePickState IcePickDetector::update(const IcePickInput& in) {
  last_t_ = in.t;
  if (state_ == IcePickState::IDLE || state_ == IcePickState::FAILED) return state_;
  if (!std::isfinite(in.depth) || !std::isfinite(in.depth_rate)) return state_;  // no estimate
  if (std::isfinite(in.vertical_accel) && std::fabs(in.vertical_accel) > c_.bump_accel) {
    bump_ = true;
  }
  const bool stopped = std::fabs(in.depth_rate) < c_.stop_rate;
  stopped_since_ = stopped ? (stopped_since_ < 0.0 ? in.t : stopped_since_) : -1.0;
  // Horizontal speed unknown (no DVL lock): judged on the depth alone.
  const bool still = !std::isfinite(in.horizontal_speed) || in.horizontal_speed < c_.settle_speed;
  still_since_ = still ? (still_since_ < 0.0 ? in.t : still_since_) : -1.0;
  if (!have_start_depth_) {
    start_depth_ = in.depth;
    have_start_depth_ = true;
  }
  const bool risen = start_depth_ - in.depth >= c_.min_rise ||
                     in.depth <= c_.contact_depth;  // started at (or above) the ice already
  const bool at_ice = std::fabs(in.depth - c_.contact_depth) <= c_.contact_tolerance;

  std::ostringstream why;
  why.precision(3);
  switch (state_) {
    case IcePickState::RISING:
      if (stopped && in.t - stopped_since_ >= c_.contact_time) {
        if (at_ice && !risen) {
          why << "stopped at " << in.depth << " m before rising " << c_.min_rise
              << " m: not yet floating up";
          reason_ = why.str();
        } else if (at_ice) {
          why << "rise stopped at " << in.depth << " m (ice expected at " << c_.contact_depth
              << " +- " << c_.contact_tolerance << " m)"
              << (bump_ ? ", touch felt by the IMU" : "");
          enter(IcePickState::CONTACT, in.t, why.str());
        } else {
          why << "stopped at " << in.depth << " m, not at the ice (" << c_.contact_depth << " +- "
              << c_.contact_tolerance << " m): still waiting";
          reason_ = why.str();
        }
      }
      break;
    case IcePickState::CONTACT:
    case IcePickState::SETTLED:
      if (in.depth_rate > c_.leave_rate) {
        why << "sinking at " << in.depth_rate << " m/s: left the ice";
        enter(IcePickState::RISING, in.t, why.str());
      } else if (state_ == IcePickState::CONTACT && still && stopped &&
                 in.t - std::max(still_since_, entered_) >= c_.settle_time) {
        enter(IcePickState::SETTLED, in.t, "resting against the ice");
      } else if (state_ == IcePickState::SETTLED && !still) {
        why << "drifting at " << in.horizontal_speed << " m/s along the ice";
        enter(IcePickState::CONTACT, in.t, why.str());
      }
      break;
    default:
      break;
  }
  if (state_ != IcePickState::SETTLED && in.t - started_ > c_.timeout) {
    why.str("");
    why << "not settled against the ice after " << c_.timeout << " s (" << reason_ << ")";
    enter(IcePickState::FAILED, in.t, why.str());
  }
  return state_;
}

}  // namespace endurance_mission
