// The profiler's safety checks, one small detector each, so every check can be tested on its own
// (test/test_safety_detectors.cpp). The Profiler feeds them at the spooler state rate and decides
// what to do when one fires (retract, stop, FAULT_HOLD); the detectors only watch.
//
// Times are in [s] (the same clock as SpoolerInput::stamp), lengths in [m], forces in [N].
#pragma once

#include <string>

#include "endurance_sonde/height_estimator.h"

namespace endurance_sonde {
struct IcePickInput;
struct SpoolerInput;
struct VehicleInput;

// True once a condition has held without a break for `duration`: the first update with the
// condition starts the clock, one without it stops it. Firing restarts it (a persisting condition
// fires again `duration` later).
class Persistence {
 public:
  explicit Persistence(double duration = 0.0) : duration_(duration) {}
  bool update(double t, bool condition);
  void reset() { since_ = -1.0; }
  bool running() const { return since_ >= 0.0; }

 private:
  double duration_;      // [s]
  double since_ = -1.0;  // [s] when the condition began; < 0: not holding
};

// The winch itself: "" when the spooler state can be acted on, else why not (a stale state is
// reported by the caller as valid = false).
std::string spoolerProblem(const SpoolerInput& spooler);

// May the sonde hang under the vehicle? Only while the mission's latest ice-pick state is SETTLED
// and no older than `timeout` [s], and the vehicle depth (the spooler's depth reference) is valid
// and no older than `timeout` either. Checked in this order; the first that fails is the status.
enum class VehicleStatus {
  ICE_PICKED,
  NO_ICE_PICK,     // no ice-pick state received
  ICE_PICK_STALE,  // the latest is older than the timeout
  NOT_SETTLED,     // the latest is another state than SETTLED
  NO_DEPTH,        // no valid vehicle depth
  DEPTH_STALE,     // the latest vehicle depth is older than the timeout
};
struct VehicleCheck {
  VehicleStatus status = VehicleStatus::NO_ICE_PICK;
  // The status in words with the ice-pick's state and reason: "RISING (vertical thrusters idle:
  // floating up)", "ice-pick state 1.5 s old (timeout 1 s): last SETTLED (...)", ...
  std::string message;
  bool ok() const { return status == VehicleStatus::ICE_PICKED; }
  bool icePickProblem() const {
    return status == VehicleStatus::NO_ICE_PICK || status == VehicleStatus::ICE_PICK_STALE ||
           status == VehicleStatus::NOT_SETTLED;
  }
};
VehicleCheck checkVehicleOnIcePick(const VehicleInput& vehicle, const IcePickInput& ice_pick,
                                   double t, double timeout);
// "STATE (reason)", or "STATE" without a reason.
std::string describeIcePick(const IcePickInput& ice_pick);

// Cable tension from the motor current, low-pass filtered (first order, `filter_time` [s]; 0 = no
// filtering). The first value after a reset is taken as it is.
class TensionFilter {
 public:
  explicit TensionFilter(double filter_time = 0.0) : filter_time_(filter_time) {}
  double update(double raw_tension, double dt);
  void reset() { initialised_ = false; }
  double value() const { return tension_; }

 private:
  double filter_time_;  // [s]
  bool initialised_ = false;
  double tension_ = 0.0;  // [N]
};

// Stall: the cable does not follow the reference (following error above `max_following_error`)
// or the tension is above `overload_tension` (a snag), for `stall_time`.
struct StallConfig {
  double max_following_error = 0.15;  // [m]
  double overload_tension = 120.0;    // [N]
  double stall_time = 0.5;            // [s]
};

enum class StallCause { NONE, FOLLOWING_ERROR, OVERLOAD };
const char* describe(StallCause cause);  // for the result message

class StallDetector {
 public:
  explicit StallDetector(const StallConfig& config = StallConfig())
      : config_(config), timer_(config.stall_time) {}
  // `following_error`: the larger of the profiler's and the drive's, in magnitude [m]. Returns the
  // cause (overload first, as it is at this update) once the stall has lasted stall_time.
  StallCause update(double t, double following_error, double tension);
  void reset() { timer_.reset(); }

 private:
  StallConfig config_;
  Persistence timer_;
};

// Slack cable while paying out: the tension stays below `slack_tension` for `slack_time` with more
// than `min_payout` out (the sonde rests on something: the bottom).
struct SlackConfig {
  double slack_tension = 9.0;  // [N]
  double slack_time = 1.0;     // [s]
  double min_payout = 1.0;     // [m] in the cradle the cable carries no weight
};

class SlackDetector {
 public:
  explicit SlackDetector(const SlackConfig& config = SlackConfig())
      : config_(config), timer_(config.slack_time) {}
  bool update(double t, bool paying_out, double payout, double tension);
  void reset() { timer_.reset(); }

 private:
  SlackConfig config_;
  Persistence timer_;
};

// Confidence: the height estimate is unusable (LOST or UNINITIALIZED); lost for longer than
// `lost_timeout` the cast gives up.
enum class EstimateStatus { USABLE, LOST, LOST_TOO_LONG };
bool estimateLost(EstimatorState state);

class LostEstimateDetector {
 public:
  explicit LostEstimateDetector(double lost_timeout = 10.0) : lost_timeout_(lost_timeout) {}
  EstimateStatus update(double t, EstimatorState state);
  void reset() { since_ = -1.0; }

 private:
  double lost_timeout_;  // [s]
  double since_ = -1.0;  // [s] when the estimate was lost; < 0: usable
};

// The hard payout limit [m]: the cable limit (goal's max payout, cable minus reserve), and with a
// usable estimate the payout that leaves `min_clearance` + `clearance_sigmas` height sigmas above
// the estimated bottom. Without a usable estimate: no further than the payout now.
struct PayoutLimitConfig {
  double cable_limit = 0.0;       // [m]
  double min_clearance = 0.4;     // [m]
  double clearance_sigmas = 3.0;  // [-]
};
double hardPayoutLimit(const PayoutLimitConfig& config, const HeightEstimate& estimate,
                       double payout);

// The cast has run longer than `max_cast_time` [s] since `start`.
bool castTimeExceeded(double t, double start, double max_cast_time);

}  // namespace endurance_sonde
