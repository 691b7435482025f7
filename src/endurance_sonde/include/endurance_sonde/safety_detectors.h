// The profiler's safety checks, one small detector each, so every check can be tested on its own
// (test/test_safety_detectors.cpp). The Profiler feeds them at the spooler state rate and decides
// what to do when one fires (retract, stop, FAULT_HOLD); the detectors only watch.
//
// Times are in [s] (the same clock as SpoolerInput::stamp), lengths in [m], forces in [N].
#pragma once

#include <string>

#include "endurance_sonde/height_estimator.h"

namespace endurance_sonde {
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

// The vehicle still rests against the ice and its state is no older than `timeout` [s]: the sonde
// may hang under it.
bool vehicleOnIcePick(const VehicleInput& vehicle, double t, double timeout);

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
