#include "endurance_sonde/profiler.h"

#include "endurance_common/params.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace endurance_sonde {
namespace {
// Control step.
constexpr double kMaxStep = 0.2;  // [s] a longer gap between spooler states is treated as this
// A repeated stamp is stepped as this: the tracker needs dt > 0.
constexpr double kMinStep = 1e-3;          // [s]
constexpr double kReferenceHistory = 2.0;  // [s] the oldest reading the reference is kept for

// Tolerances on the jerk-limited reference (the cable's own tolerance is arrive_tolerance).
constexpr double kReferenceStopped = 1e-3;  // [m/s] reference speed below which the brake is done
// A move has ended when the reference is this close to its target and at rest (the tracker's
// atRest: speed under 1e-3 m/s) and the cable within arrive_tolerance.
constexpr double kReferenceAtRest = 1e-3;          // [m]
constexpr double kArrivedReferenceSpeed = 0.005;   // [m/s] reference slower: arrived at the stop
constexpr double kArrivedReferenceOffset = 0.005;  // [m] reference this close to the stop: arrived
// Settling: the stop moved further than this many arrive_tolerance (the estimate improved), so the
// descent resumes; less is held. Hysteresis against arrive_tolerance itself.
constexpr double kResettleFactor = 3.0;  // [-]
// The result message explains a turn-around more than this many arrive_tolerance above the goal.
constexpr double kTurnNoteFactor = 2.0;  // [-]
// A picture is due when the payout is at its mark within this (the marks are a sum of
// image_spacing steps and carry its rounding).
constexpr double kImagePayoutSlack = 1e-9;  // [m]
// Stalls while hauling in: the first pauses and retries slowly, this many stop the winch.
constexpr int kMaxHaulStalls = 2;

// Goal and manual request ranges.
constexpr double kMinTargetHeight = 0.3;   // [m] the altimeter's near field
constexpr double kMaxTargetHeight = 20.0;  // [m]
constexpr double kMinBinSize = 0.01;       // [m]
constexpr double kMaxBinSize = 5.0;        // [m]
constexpr double kMaxManualDepth = 1e4;    // [m] a TO_DEPTH request deeper than this is a typo

std::string fieldError(const char* field, double value, const std::string& range) {
  std::ostringstream os;
  os << "goal field '" << field << "' = " << value << " is invalid; allowed " << range;
  return os.str();
}

std::string rangeText(double lo, double hi, const char* units, bool open_low) {
  std::ostringstream os;
  os << (open_low ? "(" : "[") << lo << ", " << hi << "] " << units << " (0 = default)";
  return os.str();
}
}  // namespace

const char* toString(Outcome outcome) {
  switch (outcome) {
    case Outcome::NONE:
      return "NONE";
    case Outcome::SUCCEEDED:
      return "SUCCEEDED";
    case Outcome::PREEMPTED:
      return "PREEMPTED";
    case Outcome::ABORTED_STALL:
      return "ABORTED_STALL";
    case Outcome::ABORTED_CONFIDENCE:
      return "ABORTED_CONFIDENCE";
    case Outcome::ABORTED_PAYOUT_LIMIT:
      return "ABORTED_PAYOUT_LIMIT";
    case Outcome::ABORTED_FAULT:
      return "ABORTED_FAULT";
    case Outcome::REJECTED:
      return "REJECTED";
  }
  return "UNKNOWN";
}

const char* toString(Phase phase) {
  switch (phase) {
    case Phase::IDLE:
      return "IDLE";
    case Phase::ICE_PICK_CHECK:
      return "ICE_PICK_CHECK";
    case Phase::DESCENDING:
      return "DESCENDING";
    case Phase::HOLDING:
      return "HOLDING";
    case Phase::SETTLING:
      return "SETTLING";
    case Phase::IMAGING:
      return "IMAGING";
    case Phase::ASCENDING:
      return "ASCENDING";
    case Phase::STOWING:
      return "STOWING";
    case Phase::RETRACTING:
      return "RETRACTING";
    case Phase::MANUAL:
      return "MANUAL";
    case Phase::FAULT_HOLD:
      return "FAULT_HOLD";
    case Phase::DONE:
      return "DONE";
  }
  return "UNKNOWN";
}

std::string validateProfilerConfig(const ProfilerConfig& c) {
  std::string error = validateSpoolGeometry(c.spool);
  if (error.empty()) error = validateMotionLimits(c.limits);
  if (error.empty()) error = validateEstimatorConfig(c.estimator);
  if (!error.empty()) return error;
  error = endurance_common::firstViolation(
      {
          {"max_motor_count_rate", c.max_motor_count_rate, 1.0, 1e9},
          {"spooler_depth_offset", c.spooler_depth_offset, -5.0, 5.0},
          {"default_target_height", c.default_target_height, 0.3, 20.0},
          {"default_descent_speed", c.default_descent_speed, 1e-3, c.limits.max_velocity},
          {"default_ascent_speed", c.default_ascent_speed, 1e-3, c.limits.max_velocity},
          {"default_bin_size", c.default_bin_size, 0.01, 5.0},
          {"cable_reserve", c.cable_reserve, 0.0, c.spool.cable_length},
          {"min_clearance", c.min_clearance, 0.05, 20.0},
          {"clearance_sigmas", c.clearance_sigmas, 0.0, 10.0},
          {"dead_reckoning_speed", c.dead_reckoning_speed, 1e-3, c.limits.max_velocity},
          {"lost_timeout", c.lost_timeout, 0.0, 3600.0},
          {"ice_pick_stable_time", c.ice_pick_stable_time, 0.0, 600.0},
          {"ice_pick_timeout", c.ice_pick_timeout, 0.1, 3600.0},
          {"vehicle_timeout", c.vehicle_timeout, 0.01, 60.0},
          {"arrive_tolerance", c.arrive_tolerance, 1e-3, 1.0},
          {"settle_time", c.settle_time, 0.0, 600.0},
          {"imaging_rise", c.imaging_rise, 0.0, 20.0},
          {"imaging_speed", c.imaging_speed, 1e-3, c.limits.max_velocity},
          {"image_spacing", c.image_spacing, 1e-3, 10.0},
          {"led_warmup", c.led_warmup, 0.0, 10.0},
          {"stow_slow_zone", c.stow_slow_zone, 0.0, 20.0},
          {"stow_speed", c.stow_speed, 1e-3, c.limits.max_velocity},
          {"stow_tolerance", c.stow_tolerance, 1e-3, 1.0},
          {"position_gain", c.position_gain, 0.0, 100.0},
          {"max_following_error", c.max_following_error, 1e-3, 10.0},
          {"stall_time", c.stall_time, 0.0, 60.0},
          {"stall_retry_delay", c.stall_retry_delay, 0.0, 600.0},
          {"motor_torque_constant", c.motor_torque_constant, 1e-6, 100.0},
          {"current_sign", c.current_sign, -1.0, 1.0},
          {"sonde_wet_weight", c.sonde_wet_weight, 0.1, 1e4},
          {"slack_fraction", c.slack_fraction, 0.0, 1.0},
          {"overload_factor", c.overload_factor, 1.0, 100.0},
          {"tension_filter_time", c.tension_filter_time, 0.0, 60.0},
          {"slack_time", c.slack_time, 0.0, 60.0},
          {"slack_min_payout", c.slack_min_payout, 0.0, c.spool.cable_length},
          {"max_cast_time", c.max_cast_time, 1.0, 86400.0},
      },
      "profiler parameter ");
  if (!error.empty()) return error;
  if (std::fabs(c.current_sign) != 1.0) return "profiler parameter 'current_sign' must be +1 or -1";
  return "";
}

Profiler::Profiler(const ProfilerConfig& config)
    : config_(config),
      kinematics_(config.spool),
      estimator_(config.estimator),
      binner_(std::make_unique<ProfileBinner>(config.default_bin_size)),
      tracker_(config.limits),
      ice_pick_stable_(config.ice_pick_stable_time),
      lost_estimate_(config.lost_timeout),
      stall_(StallConfig{config.max_following_error,
                         config.overload_factor * config.sonde_wet_weight, config.stall_time}),
      slack_(SlackConfig{config.slack_fraction * config.sonde_wet_weight, config.slack_time,
                         config.slack_min_payout}),
      tension_(config.tension_filter_time) {
  const std::string error = validateProfilerConfig(config_);
  if (!error.empty()) throw std::invalid_argument(error);
}

std::string Profiler::validateGoal(const ProfileGoal& goal, ProfileGoal* normalized) const {
  ProfileGoal g = goal;
  const double cable_limit = config_.spool.cable_length - config_.cable_reserve;
  const double v_max = config_.limits.max_velocity;
  if (!std::isfinite(g.target_height) || g.target_height < 0.0 ||
      (g.target_height != 0.0 &&
       (g.target_height < kMinTargetHeight || g.target_height > kMaxTargetHeight)))
    return fieldError("target_height", g.target_height,
                      rangeText(kMinTargetHeight, kMaxTargetHeight, "m", false));
  if (!std::isfinite(g.max_payout) || g.max_payout < 0.0 || g.max_payout > cable_limit)
    return fieldError("max_payout", g.max_payout,
                      rangeText(0.0, cable_limit, "m (cable length minus reserve)", true));
  if (!std::isfinite(g.descent_speed) || g.descent_speed < 0.0 || g.descent_speed > v_max)
    return fieldError("descent_speed", g.descent_speed, rangeText(0.0, v_max, "m/s", true));
  if (!std::isfinite(g.ascent_speed) || g.ascent_speed < 0.0 || g.ascent_speed > v_max)
    return fieldError("ascent_speed", g.ascent_speed, rangeText(0.0, v_max, "m/s", true));
  if (!std::isfinite(g.bin_size) || g.bin_size < 0.0 ||
      (g.bin_size != 0.0 && (g.bin_size < kMinBinSize || g.bin_size > kMaxBinSize)))
    return fieldError("bin_size", g.bin_size, rangeText(kMinBinSize, kMaxBinSize, "m", false));
  if (g.target_height == 0.0) g.target_height = config_.default_target_height;
  if (g.max_payout == 0.0) g.max_payout = cable_limit;
  if (g.descent_speed == 0.0) g.descent_speed = config_.default_descent_speed;
  if (g.ascent_speed == 0.0) g.ascent_speed = config_.default_ascent_speed;
  if (g.bin_size == 0.0) g.bin_size = config_.default_bin_size;
  if (normalized) *normalized = g;
  return "";
}

bool Profiler::active() const {
  return phase_ != Phase::IDLE && phase_ != Phase::DONE && phase_ != Phase::FAULT_HOLD;
}

bool Profiler::startCast(const ProfileGoal& goal, double stamp, std::string* error) {
  ProfileGoal normalized;
  std::string message = validateGoal(goal, &normalized);
  if (message.empty() && active())
    message =
        std::string("a cast or manual move is already running (phase ") + toString(phase_) + ")";
  if (message.empty() && phase_ == Phase::FAULT_HOLD)
    message = "the winch is in FAULT_HOLD after a stall; recover it in manual mode first";
  if (!message.empty()) {
    if (error) *error = message;
    return false;
  }
  goal_ = normalized;
  binner_ = std::make_unique<ProfileBinner>(goal_.bin_size);
  estimator_.reset();
  if (have_prior_) estimator_.setBottomPrior(stamp, prior_depth_, prior_sigma_, prior_source_);
  result_ = ProfileResult();
  pending_outcome_ = Outcome::NONE;
  pending_message_.clear();
  phase_ = Phase::ICE_PICK_CHECK;
  start_stamp_ = stamp;
  phase_stamp_ = stamp;
  ice_pick_stable_.reset();
  waiting_.clear();
  lost_estimate_.reset();
  stall_.reset();
  slack_.reset();
  retry_at_ = -1.0;
  stall_count_ = 0;
  payout_limited_ = false;
  tension_.reset();
  tracker_.setLimits(config_.limits);
  resetTracker(spooler_.payout);
  target_payout_ = spooler_.payout;
  return true;
}

bool Profiler::startManual(const ManualRequest& request, double stamp, std::string* error) {
  std::ostringstream os;
  const double cable_limit = config_.spool.cable_length - config_.cable_reserve;
  if (active())
    os << "a cast or manual move is already running (phase " << toString(phase_) << ")";
  else if (!std::isfinite(request.speed) || request.speed > config_.limits.max_velocity)
    os << "manual field 'speed' = " << request.speed << " m/s outside (-inf, "
       << config_.limits.max_velocity << "] (<= 0 = default)";
  else if (request.mode == ManualRequest::Mode::RELATIVE &&
           (!std::isfinite(request.distance) ||
            spooler_.payout + request.distance < -config_.stow_tolerance ||
            spooler_.payout + request.distance > cable_limit))
    os << "manual field 'distance' = " << request.distance << " m would put the payout outside [0, "
       << cable_limit << "] m";
  else if (request.mode == ManualRequest::Mode::TO_DEPTH &&
           (!std::isfinite(request.depth) || request.depth < 0.0 ||
            request.depth > kMaxManualDepth))
    os << "manual field 'depth' = " << request.depth << " m outside [0, " << kMaxManualDepth
       << "] m";
  const std::string message = os.str();
  if (!message.empty()) {
    if (error) *error = message;
    return false;
  }
  if (!estimator_.hasSondeDepth()) {
    estimator_.reset();
    if (have_prior_) estimator_.setBottomPrior(stamp, prior_depth_, prior_sigma_, prior_source_);
  }
  manual_speed_ = request.speed > 0.0 ? request.speed : config_.default_descent_speed;
  manual_to_depth_ = request.mode == ManualRequest::Mode::TO_DEPTH;
  manual_depth_ = request.depth;
  if (request.mode == ManualRequest::Mode::RELATIVE)
    manual_target_ = std::max(0.0, spooler_.payout + request.distance);
  else if (request.mode == ManualRequest::Mode::STOW)
    manual_target_ = 0.0;
  else
    manual_target_ = spooler_.payout;
  result_ = ProfileResult();
  pending_outcome_ = Outcome::NONE;
  phase_ = Phase::MANUAL;
  start_stamp_ = stamp;
  phase_stamp_ = stamp;
  stall_.reset();
  slack_.reset();
  stall_count_ = 0;
  tension_.reset();
  resetTracker(spooler_.payout);
  return true;
}

void Profiler::requestPreempt(double /*stamp*/) {
  if (phase_ == Phase::ICE_PICK_CHECK) {
    finish(Outcome::PREEMPTED, "preempted before the descent");
    return;
  }
  if (phase_ == Phase::MANUAL) {
    // A manual move stops where it is: the operator decides what comes next.
    finish(Outcome::PREEMPTED, "manual move preempted");
    return;
  }
  if (active() && phase_ != Phase::RETRACTING)
    beginRetract(Outcome::PREEMPTED, "preempted: retracting the sonde");
}

void Profiler::setBottomPrior(double stamp, double bottom_depth, double sigma,
                              BottomSource source) {
  if (!std::isfinite(bottom_depth) || !std::isfinite(sigma) || sigma <= 0.0) return;
  have_prior_ = true;
  prior_depth_ = bottom_depth;
  prior_sigma_ = sigma;
  prior_source_ = source;
  estimator_.setBottomPrior(stamp, bottom_depth, sigma, source);
}

void Profiler::addAltimeter(double stamp, double range, bool valid) {
  estimator_.updateAltimeter(stamp, range, valid);
}

void Profiler::addSample(const SondeSampleData& sample) {
  estimator_.updatePressure(sample.stamp, sample.depth);
  if (phase_ != Phase::IDLE && phase_ != Phase::DONE && binner_->add(sample)) {
    result_.samples = binner_->samples().size();
    result_.deepest_depth = std::max(result_.deepest_depth, sample.depth);
  }
}

void Profiler::updateVehicle(const VehicleInput& vehicle) { vehicle_ = vehicle; }

void Profiler::updateIcePick(const IcePickInput& ice_pick) { ice_pick_ = ice_pick; }

void Profiler::beginRetract(Outcome outcome, const std::string& message) {
  pending_outcome_ = outcome;
  pending_message_ = message;
  phase_ = Phase::RETRACTING;
  phase_stamp_ = last_stamp_;
  stall_.reset();
}

void Profiler::finish(Outcome outcome, const std::string& message) {
  result_.outcome = outcome;
  result_.message = message;
  result_.samples = binner_->samples().size();
  result_.duration = last_stamp_ - start_stamp_;
  phase_ = Phase::DONE;
  phase_stamp_ = last_stamp_;
}

double Profiler::tensionFromCurrent(double current, double payout) const {
  return config_.current_sign * current * config_.motor_torque_constant * config_.spool.gear_ratio /
         kinematics_.effectiveRadius(std::max(0.0, payout));
}

double Profiler::payoutLimit(const HeightEstimate& e, double payout) const {
  PayoutLimitConfig limit;
  limit.cable_limit =
      std::min(goal_.max_payout > 0.0 ? goal_.max_payout : std::numeric_limits<double>::infinity(),
               config_.spool.cable_length - config_.cable_reserve);
  limit.min_clearance = config_.min_clearance;
  limit.clearance_sigmas = config_.clearance_sigmas;
  return hardPayoutLimit(limit, e, payout);
}

void Profiler::resetTracker(double position, double velocity, double acceleration) {
  tracker_.reset(position, velocity, acceleration);
  reference_history_.clear();
}

void Profiler::recordReference() {
  reference_history_.emplace_back(last_stamp_, tracker_.state().position);
  while (reference_history_.size() > 2 &&
         reference_history_.front().first < last_stamp_ - kReferenceHistory)
    reference_history_.pop_front();
}

double Profiler::referenceAt(double t) const {
  if (reference_history_.empty() || t >= reference_history_.back().first)
    return tracker_.state().position;
  if (t <= reference_history_.front().first) return reference_history_.front().second;
  const auto after = std::lower_bound(
      reference_history_.begin(), reference_history_.end(), t,
      [](const std::pair<double, double>& e, double time) { return e.first < time; });
  const auto before = std::prev(after);
  const double span = after->first - before->first;
  const double w = span > 0.0 ? (t - before->first) / span : 1.0;
  return before->second + w * (after->second - before->second);
}

double Profiler::positionError(const SpoolerInput& spooler) const {
  const double measured =
      std::isfinite(spooler.measured) ? std::min(spooler.measured, spooler.stamp) : spooler.stamp;
  return referenceAt(measured) - spooler.payout;
}

SpoolCommandOut Profiler::track(double target, double speed, double dt,
                                const SpoolerInput& spooler) {
  const MotionState& ref = tracker_.step(target, speed, dt);
  recordReference();
  SpoolCommandOut cmd;
  cmd.mode = SpoolCommandOut::Mode::VELOCITY;
  const double v_cap = std::min(
      config_.limits.max_velocity,
      kinematics_.cableSpeedLimit(config_.max_motor_count_rate, std::max(0.0, spooler.payout)));
  cmd.payout_rate =
      std::clamp(ref.velocity + config_.position_gain * positionError(spooler), -v_cap, v_cap);
  return cmd;
}

SpoolCommandOut Profiler::brake(double dt, const SpoolerInput& spooler) {
  const MotionState& ref = tracker_.stepBrake(dt);
  recordReference();
  SpoolCommandOut cmd;
  cmd.mode = SpoolCommandOut::Mode::VELOCITY;
  cmd.payout_rate = std::clamp(ref.velocity + config_.position_gain * positionError(spooler),
                               -config_.limits.max_velocity, config_.limits.max_velocity);
  return cmd;
}

bool Profiler::safetyChecks(const SpoolerInput& s, double dt) {
  if (!checkSpooler(s)) return false;
  tension_.update(tensionFromCurrent(s.motor_current, s.payout), dt);
  checkVehicle(s);
  if (!checkStall(s)) return false;
  if (!checkSlack(s)) return false;
  checkCastTime(s.stamp);
  return true;
}

bool Profiler::checkSpooler(const SpoolerInput& s) {
  const std::string problem = spoolerProblem(s);
  if (problem.empty()) return true;
  result_.outcome = Outcome::ABORTED_FAULT;
  result_.message = problem;
  result_.duration = s.stamp - start_stamp_;
  phase_ = Phase::FAULT_HOLD;
  return false;
}

void Profiler::checkVehicle(const SpoolerInput& s) {
  // The vehicle must stay on the ice while the sonde hangs under it; hauling in goes on regardless.
  const bool exempt = phase_ == Phase::RETRACTING || phase_ == Phase::MANUAL ||
                      phase_ == Phase::ASCENDING || phase_ == Phase::STOWING;
  if (exempt) return;
  const VehicleCheck v =
      checkVehicleOnIcePick(vehicle_, ice_pick_, s.stamp, config_.vehicle_timeout);
  if (v.ok()) return;
  std::string why;
  if (v.status == VehicleStatus::NOT_SETTLED)
    why = "vehicle left the ice-pick: ice-pick " + v.message;
  else if (v.icePickProblem())
    why = "ice-pick lost: " + v.message;
  else
    why = "vehicle depth lost: " + v.message;
  beginRetract(Outcome::ABORTED_FAULT, why + "; retracting");
  resetTracker(s.payout, tracker_.state().velocity, tracker_.state().acceleration);
}

bool Profiler::checkStall(const SpoolerInput& s) {
  // The cable does not follow the reference (as it was when the payout was read), or the drive
  // says so, or the tension says it is snagged.
  const double following = std::max(std::fabs(positionError(s)), std::fabs(s.following_error));
  const StallCause cause = stall_.update(s.stamp, following, tension_.value());
  if (cause == StallCause::NONE) return true;
  ++stall_count_;
  const std::string why = describe(cause);
  resetTracker(s.payout);
  const bool hauling = phase_ == Phase::RETRACTING || phase_ == Phase::ASCENDING ||
                       phase_ == Phase::STOWING || phase_ == Phase::IMAGING;
  if (!hauling && phase_ != Phase::MANUAL) {
    beginRetract(Outcome::ABORTED_STALL, "stall on the way down (" + why + "): retracting");
  } else if (stall_count_ >= kMaxHaulStalls || phase_ == Phase::MANUAL) {
    result_.outcome = Outcome::ABORTED_STALL;
    result_.message = "stall while hauling in (" + why + "): winch stopped, sonde out";
    result_.duration = s.stamp - start_stamp_;
    phase_ = Phase::FAULT_HOLD;
    return false;
  } else {
    // One slow retry after a pause: a snag can free itself when the cable relaxes.
    if (pending_outcome_ == Outcome::NONE) {
      pending_outcome_ = Outcome::ABORTED_STALL;
      pending_message_ = "stall while hauling in (" + why + "), recovered by a slow retry";
    }
    retry_at_ = s.stamp + config_.stall_retry_delay;
    phase_ = Phase::RETRACTING;
  }
  return true;
}

bool Profiler::checkSlack(const SpoolerInput& s) {
  // Slack cable while paying out: the sonde rests on something (the bottom) -> come back up.
  const bool paying_out = phase_ == Phase::DESCENDING || phase_ == Phase::SETTLING ||
                          phase_ == Phase::HOLDING ||
                          (phase_ == Phase::MANUAL && tracker_.state().velocity > 0.0);
  if (!slack_.update(s.stamp, paying_out, s.payout, tension_.value())) return true;
  resetTracker(s.payout);
  if (phase_ == Phase::MANUAL) {
    finish(Outcome::ABORTED_STALL, "slack cable during the manual move: stopped");
    return false;
  }
  beginRetract(Outcome::ABORTED_STALL, "slack cable: sonde resting on the bottom? retracting");
  return true;
}

void Profiler::checkCastTime(double t) {
  if (castTimeExceeded(t, start_stamp_, config_.max_cast_time) && phase_ != Phase::RETRACTING)
    beginRetract(Outcome::ABORTED_FAULT, "cast time limit exceeded: retracting");
}

void Profiler::enterPhase(Phase phase, double t) {
  phase_ = phase;
  phase_stamp_ = t;
}

bool Profiler::arrivedAt(double target, double payout) const {
  const MotionState& ref = tracker_.state();
  return std::fabs(payout - target) <= config_.arrive_tolerance &&
         std::fabs(ref.velocity) < kArrivedReferenceSpeed &&
         std::fabs(ref.position - target) < kArrivedReferenceOffset;
}

bool Profiler::stoppedAt(double target, double payout) const {
  return tracker_.atRest(kReferenceAtRest, target) &&
         std::fabs(payout - target) <= config_.arrive_tolerance;
}

SpoolCommandOut Profiler::step(const SpoolerInput& spooler) {
  SpoolCommandOut cmd;  // STOP, LED off by default: the safe command
  const double t = spooler.stamp;
  double dt = have_stamp_ ? std::clamp(t - last_stamp_, 0.0, kMaxStep) : 0.0;
  have_stamp_ = true;
  last_stamp_ = t;
  spooler_ = spooler;
  // A stale vehicle depth is no depth reference for the spooler.
  if (spooler.valid && vehicle_.valid && t - vehicle_.stamp <= config_.vehicle_timeout)
    estimator_.updatePayout(t, spooler.payout, vehicle_.depth + config_.spooler_depth_offset);
  const HeightEstimate est = estimator_.estimate(t);

  if (!active()) return cmd;
  if (dt <= 0.0) dt = kMinStep;
  if (phase_ != Phase::ICE_PICK_CHECK && !safetyChecks(spooler, dt)) return cmd;

  switch (phase_) {
    case Phase::ICE_PICK_CHECK:
      return stepIcePickCheck(spooler, est);
    case Phase::DESCENDING:
      return stepDescending(spooler, est, dt);
    case Phase::HOLDING:
      return stepHolding(spooler, est, dt);
    case Phase::SETTLING:
      return stepSettling(spooler, est, dt);
    case Phase::IMAGING:
      return stepImaging(spooler, dt);
    case Phase::ASCENDING:
      return stepAscending(spooler, dt);
    case Phase::STOWING:
      return stepStowing(spooler, dt);
    case Phase::RETRACTING:
      return stepRetracting(spooler, dt);
    case Phase::MANUAL:
      return stepManual(spooler, est, dt);
    case Phase::IDLE:
    case Phase::FAULT_HOLD:
    case Phase::DONE:
      break;
  }
  return cmd;
}

SpoolCommandOut Profiler::stepIcePickCheck(const SpoolerInput& s, const HeightEstimate& est) {
  const double t = s.stamp;
  turn_note_.clear();
  const VehicleCheck vehicle =
      checkVehicleOnIcePick(vehicle_, ice_pick_, t, config_.vehicle_timeout);
  // A winch that is not ready yet keeps the cast waiting (up to ice_pick_timeout).
  const std::string winch = spoolerProblem(s);
  if (ice_pick_stable_.update(t, vehicle.ok() && winch.empty())) {
    waiting_.clear();
    enterPhase(Phase::DESCENDING, t);
    resetTracker(s.payout);
    result_.start_depth = est.sonde_depth;
    return SpoolCommandOut();
  }
  std::ostringstream os;
  os.precision(3);
  std::string abort;  // the result message should ice_pick_timeout be over
  if (vehicle.icePickProblem()) {
    os << "waiting for the ice-pick: " << vehicle.message;
    abort = std::string("ice-pick not SETTLED within ice_pick_timeout: ") +
            (vehicle.status == VehicleStatus::NOT_SETTLED ? "last " : "") + vehicle.message;
  } else if (!vehicle.ok()) {
    os << "waiting for the vehicle depth: " << vehicle.message;
    abort = "vehicle depth not available within ice_pick_timeout: " + vehicle.message;
  } else if (!winch.empty()) {
    os << "waiting for the spooler: " << winch;
    abort = "spooler not ready (stale or faulted) within ice_pick_timeout: " + winch;
  } else {
    os << "waiting for the ice-pick to stay SETTLED for ice_pick_stable_time ("
       << config_.ice_pick_stable_time << " s): " << vehicle.message;
    abort = "ice-pick not SETTLED for ice_pick_stable_time within ice_pick_timeout: last " +
            vehicle.message;
  }
  waiting_ = os.str();
  if (t - start_stamp_ > config_.ice_pick_timeout) {
    waiting_.clear();
    finish(Outcome::ABORTED_FAULT, abort);
  }
  return SpoolCommandOut();
}

bool Profiler::holdWhileLost(const SpoolerInput& s, const HeightEstimate& est, double dt,
                             SpoolCommandOut* cmd) {
  const EstimateStatus status = lost_estimate_.update(s.stamp, est.state);
  if (status == EstimateStatus::USABLE) return false;
  // Stop the descent; give the estimate lost_timeout to come back.
  phase_ = Phase::HOLDING;
  if (status == EstimateStatus::LOST_TOO_LONG)
    beginRetract(Outcome::ABORTED_CONFIDENCE,
                 "height estimate lost for longer than lost_timeout: retracting");
  *cmd = brake(dt, s);
  return true;
}

Profiler::Approach Profiler::approachBottom(const SpoolerInput& s, const HeightEstimate& est,
                                            double dt) {
  Approach a;
  const bool locked = est.state == EstimatorState::ALTIMETER_LOCKED;
  double speed = goal_.descent_speed;
  if (!locked) speed = std::min(speed, config_.dead_reckoning_speed);
  // Without lock the stop height grows with the uncertainty so the margin stays honest.
  const double h_goal = std::max(
      goal_.target_height, config_.min_clearance + config_.clearance_sigmas * est.height_sigma);
  double target = s.payout + (est.height - h_goal);
  const double hard_limit = payoutLimit(est, s.payout);
  const double cable_limit = config_.spool.cable_length - config_.cable_reserve;
  const double goal_limit = std::min(goal_.max_payout, cable_limit);
  payout_limited_ = target > goal_limit;
  target = std::min(target, goal_limit);
  target = std::max(target, 0.0);
  if (s.payout > hard_limit + config_.arrive_tolerance) {
    // Inside the hard limit: stop now rather than trust the smooth stop.
    a.cmd = brake(dt, s);
    a.braking = true;
    a.target = std::min(target, hard_limit);
    target_payout_ = tracker_.state().position;
    return a;
  }
  a.target = std::min(target, hard_limit);
  target_payout_ = a.target;
  a.cmd = track(a.target, speed, dt, s);
  return a;
}

SpoolCommandOut Profiler::stepDescending(const SpoolerInput& s, const HeightEstimate& est,
                                         double dt) {
  SpoolCommandOut cmd;
  if (holdWhileLost(s, est, dt, &cmd)) return cmd;
  const Approach a = approachBottom(s, est, dt);
  if (a.braking) {
    if (std::fabs(tracker_.state().velocity) < kReferenceStopped)
      enterPhase(Phase::SETTLING, s.stamp);
    return a.cmd;
  }
  if (!arrivedAt(a.target, s.payout)) return a.cmd;
  enterPhase(Phase::SETTLING, s.stamp);
  // Settling starts now: with settle_time 0 the turn-around is at once.
  if (s.stamp - phase_stamp_ >= config_.settle_time) turnAround(s, est);
  return a.cmd;
}

SpoolCommandOut Profiler::stepHolding(const SpoolerInput& s, const HeightEstimate& est, double dt) {
  SpoolCommandOut cmd;
  if (holdWhileLost(s, est, dt, &cmd)) return cmd;
  enterPhase(Phase::DESCENDING, s.stamp);  // the estimate is back
  return stepDescending(s, est, dt);
}

SpoolCommandOut Profiler::stepSettling(const SpoolerInput& s, const HeightEstimate& est,
                                       double dt) {
  SpoolCommandOut cmd;
  if (holdWhileLost(s, est, dt, &cmd)) return cmd;
  const Approach a = approachBottom(s, est, dt);
  if (a.braking) return a.cmd;
  if (!arrivedAt(a.target, s.payout) &&
      std::fabs(s.payout - a.target) > kResettleFactor * config_.arrive_tolerance) {
    enterPhase(Phase::DESCENDING, s.stamp);  // the estimate moved: keep going
    return a.cmd;
  }
  if (s.stamp - phase_stamp_ >= config_.settle_time) turnAround(s, est);
  return a.cmd;
}

void Profiler::turnAround(const SpoolerInput& s, const HeightEstimate& est) {
  result_.final_height = est.height;
  result_.final_height_sigma = est.height_sigma;
  result_.final_estimator_state = est.state;
  turn_payout_ = s.payout;
  turn_note_.clear();
  if (est.height > goal_.target_height + kTurnNoteFactor * config_.arrive_tolerance) {
    std::ostringstream os;
    os.precision(3);
    os << "; turned at " << est.height << " m above the bottom instead of " << goal_.target_height
       << " m: height estimate " << toString(est.state) << " with sigma " << est.height_sigma
       << " m kept the safety margin";
    turn_note_ = os.str();
  }
  if (payout_limited_) {
    pending_outcome_ = Outcome::ABORTED_PAYOUT_LIMIT;
    pending_message_ = "max_payout reached before the target height";
  }
  if (goal_.bottom_images && !payout_limited_ && config_.imaging_rise > 0.0) {
    phase_ = Phase::IMAGING;
    next_image_payout_ = turn_payout_;
  } else {
    phase_ = Phase::ASCENDING;
  }
  phase_stamp_ = s.stamp;
}

SpoolCommandOut Profiler::stepImaging(const SpoolerInput& s, double dt) {
  const double t = s.stamp;
  const double target = std::max(0.0, turn_payout_ - config_.imaging_rise);
  target_payout_ = target;
  SpoolCommandOut cmd = track(target, config_.imaging_speed, dt, s);
  cmd.led_on = true;
  if (t - phase_stamp_ >= config_.led_warmup &&
      s.payout <= next_image_payout_ + kImagePayoutSlack) {
    cmd.capture_image = true;
    ++result_.images_taken;
    next_image_payout_ -= config_.image_spacing;
  }
  if (stoppedAt(target, s.payout)) enterPhase(Phase::ASCENDING, t);
  return cmd;
}

SpoolCommandOut Profiler::stepAscending(const SpoolerInput& s, double dt) {
  // The last stow_slow_zone is hauled in slowly (haulIn), as the phase STOWING.
  if (s.payout < config_.stow_slow_zone) phase_ = Phase::STOWING;
  return haulIn(s, dt, castAscentSpeed(goal_.ascent_speed));
}

SpoolCommandOut Profiler::stepStowing(const SpoolerInput& s, double dt) {
  return haulIn(s, dt, castAscentSpeed(goal_.ascent_speed));
}

SpoolCommandOut Profiler::stepRetracting(const SpoolerInput& s, double dt) {
  // After a stall while hauling in: pause until retry_at_, then the slow retry.
  if (retry_at_ >= 0.0 && s.stamp < retry_at_) return brake(dt, s);
  if (retry_at_ >= 0.0) return haulIn(s, dt, config_.stow_speed);
  // A preempted cast comes up at least at the stow speed.
  return haulIn(s, dt,
                castAscentSpeed(pending_outcome_ == Outcome::PREEMPTED
                                    ? std::max(goal_.ascent_speed, config_.stow_speed)
                                    : goal_.ascent_speed));
}

double Profiler::castAscentSpeed(double speed) const {
  return speed > 0.0 ? speed : config_.default_ascent_speed;
}

SpoolCommandOut Profiler::haulIn(const SpoolerInput& s, double dt, double speed) {
  if (s.payout < config_.stow_slow_zone) speed = std::min(speed, config_.stow_speed);
  target_payout_ = 0.0;
  const SpoolCommandOut cmd = track(0.0, speed, dt, s);
  if (s.payout <= config_.stow_tolerance && tracker_.atRest(kReferenceAtRest, 0.0)) {
    const bool clean = pending_outcome_ == Outcome::NONE;
    finish(
        clean ? Outcome::SUCCEEDED : pending_outcome_,
        (clean ? "cast complete, sonde stowed" : pending_message_ + "; sonde stowed") + turn_note_);
    return SpoolCommandOut();
  }
  return cmd;
}

SpoolCommandOut Profiler::stepManual(const SpoolerInput& s, const HeightEstimate& est, double dt) {
  const double cable_limit = config_.spool.cable_length - config_.cable_reserve;
  double target = manual_target_;
  if (manual_to_depth_ && est.state != EstimatorState::UNINITIALIZED)
    target = s.payout + (manual_depth_ - est.sonde_depth);
  target = std::clamp(target, 0.0, cable_limit);
  const double hard_limit = payoutLimit(est, s.payout);
  const bool limited = target > hard_limit;
  // At the limit: no further down, but a move that is already beyond it may still come up.
  if (limited) target = std::max(std::min(target, hard_limit), std::min(s.payout, target));
  target_payout_ = target;
  double speed = manual_speed_;
  if (est.state != EstimatorState::ALTIMETER_LOCKED && target > s.payout)
    speed = std::min(speed, config_.dead_reckoning_speed);
  if (target < config_.stow_slow_zone && s.payout < config_.stow_slow_zone)
    speed = std::min(speed, config_.stow_speed);
  const SpoolCommandOut cmd = track(target, speed, dt, s);
  if (stoppedAt(target, s.payout)) {
    finish(limited ? Outcome::ABORTED_PAYOUT_LIMIT : Outcome::SUCCEEDED,
           limited ? "manual move stopped at the hard payout limit above the bottom"
                   : "manual move complete");
    return SpoolCommandOut();
  }
  return cmd;
}

ProfilerFeedback Profiler::feedback() const {
  ProfilerFeedback f;
  f.phase = phase_;
  f.estimate = estimator_.estimate(last_stamp_);
  f.payout = spooler_.payout;
  f.reference_payout = tracker_.state().position;
  f.target_payout = target_payout_;
  f.tension = tension_.value();
  f.samples = binner_->samples().size();
  if (phase_ == Phase::ICE_PICK_CHECK) f.waiting = waiting_;
  return f;
}

}  // namespace endurance_sonde
