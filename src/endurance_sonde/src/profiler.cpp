#include "endurance_sonde/profiler.h"

#include "endurance_common/params.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace endurance_sonde {
namespace {
constexpr double kMaxStep = 0.2;  // [s] a longer gap between spooler states is treated as this
constexpr double kReferenceHistory = 2.0;  // [s] the oldest reading the reference is kept for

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
          {"ice_pick_max_depth_rate", c.ice_pick_max_depth_rate, 1e-4, 10.0},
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
      tracker_(config.limits) {
  const std::string error = validateProfilerConfig(config_);
  if (!error.empty()) throw std::invalid_argument(error);
}

std::string Profiler::validateGoal(const ProfileGoal& goal, ProfileGoal* normalized) const {
  ProfileGoal g = goal;
  const double cable_limit = config_.spool.cable_length - config_.cable_reserve;
  const double v_max = config_.limits.max_velocity;
  if (!std::isfinite(g.target_height) || g.target_height < 0.0 ||
      (g.target_height != 0.0 && (g.target_height < 0.3 || g.target_height > 20.0)))
    return fieldError("target_height", g.target_height, rangeText(0.3, 20.0, "m", false));
  if (!std::isfinite(g.max_payout) || g.max_payout < 0.0 || g.max_payout > cable_limit)
    return fieldError("max_payout", g.max_payout,
                      rangeText(0.0, cable_limit, "m (cable length minus reserve)", true));
  if (!std::isfinite(g.descent_speed) || g.descent_speed < 0.0 || g.descent_speed > v_max)
    return fieldError("descent_speed", g.descent_speed, rangeText(0.0, v_max, "m/s", true));
  if (!std::isfinite(g.ascent_speed) || g.ascent_speed < 0.0 || g.ascent_speed > v_max)
    return fieldError("ascent_speed", g.ascent_speed, rangeText(0.0, v_max, "m/s", true));
  if (!std::isfinite(g.bin_size) || g.bin_size < 0.0 ||
      (g.bin_size != 0.0 && (g.bin_size < 0.01 || g.bin_size > 5.0)))
    return fieldError("bin_size", g.bin_size, rangeText(0.01, 5.0, "m", false));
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
  stable_since_ = -1.0;
  lost_since_ = -1.0;
  stall_since_ = -1.0;
  slack_since_ = -1.0;
  retry_at_ = -1.0;
  stall_count_ = 0;
  payout_limited_ = false;
  tension_init_ = false;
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
           (!std::isfinite(request.depth) || request.depth < 0.0 || request.depth > 1e4))
    os << "manual field 'depth' = " << request.depth << " m outside [0, 10000] m";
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
  stall_since_ = -1.0;
  slack_since_ = -1.0;
  stall_count_ = 0;
  tension_init_ = false;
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

void Profiler::beginRetract(Outcome outcome, const std::string& message) {
  pending_outcome_ = outcome;
  pending_message_ = message;
  phase_ = Phase::RETRACTING;
  phase_stamp_ = last_stamp_;
  stall_since_ = -1.0;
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

double Profiler::hardPayoutLimit(const HeightEstimate& e, double payout) const {
  const double cable_limit = std::min(goal_.max_payout > 0.0 ? goal_.max_payout : 1e9,
                                      config_.spool.cable_length - config_.cable_reserve);
  if (e.state == EstimatorState::LOST || e.state == EstimatorState::UNINITIALIZED)
    return std::min(cable_limit, payout);
  const double bottom_limit =
      payout + e.height - config_.min_clearance - config_.clearance_sigmas * e.height_sigma;
  return std::min(cable_limit, bottom_limit);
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
  const double t = s.stamp;
  // The winch itself.
  if (!s.valid || s.fault) {
    result_.outcome = Outcome::ABORTED_FAULT;
    result_.message = s.fault ? "spooler reports a fault: winch stopped" : "spooler state invalid";
    result_.duration = t - start_stamp_;
    phase_ = Phase::FAULT_HOLD;
    return false;
  }
  const double tension_raw = tensionFromCurrent(s.motor_current, s.payout);
  if (!tension_init_) {
    tension_ = tension_raw;
    tension_init_ = true;
  } else {
    const double alpha =
        config_.tension_filter_time > 0.0 ? std::min(1.0, dt / config_.tension_filter_time) : 1.0;
    tension_ += alpha * (tension_raw - tension_);
  }

  // The vehicle must stay on the ice while the sonde hangs under it.
  const bool vehicle_ok =
      vehicle_.valid && vehicle_.ice_picked && (t - vehicle_.stamp) <= config_.vehicle_timeout;
  if (!vehicle_ok && phase_ != Phase::RETRACTING && phase_ != Phase::MANUAL &&
      phase_ != Phase::ASCENDING && phase_ != Phase::STOWING) {
    beginRetract(Outcome::ABORTED_FAULT, "vehicle left the ice-pick (or its state is stale)");
    resetTracker(s.payout, tracker_.state().velocity, tracker_.state().acceleration);
  }

  // Stall: the cable does not follow the reference (as it was when the payout was read), or the
  // drive says so.
  const double following = std::max(std::fabs(positionError(s)), std::fabs(s.following_error));
  const bool overload = tension_ > config_.overload_factor * config_.sonde_wet_weight;
  if (following > config_.max_following_error || overload) {
    if (stall_since_ < 0.0) stall_since_ = t;
  } else {
    stall_since_ = -1.0;
  }
  if (stall_since_ >= 0.0 && t - stall_since_ >= config_.stall_time) {
    stall_since_ = -1.0;
    ++stall_count_;
    const std::string why = overload ? "cable tension above the overload limit"
                                     : "winch following error above the limit";
    resetTracker(s.payout);
    const bool hauling = phase_ == Phase::RETRACTING || phase_ == Phase::ASCENDING ||
                         phase_ == Phase::STOWING || phase_ == Phase::IMAGING;
    if (!hauling && phase_ != Phase::MANUAL) {
      beginRetract(Outcome::ABORTED_STALL, "stall on the way down (" + why + "): retracting");
    } else if (stall_count_ >= 2 || phase_ == Phase::MANUAL) {
      result_.outcome = Outcome::ABORTED_STALL;
      result_.message = "stall while hauling in (" + why + "): winch stopped, sonde out";
      result_.duration = t - start_stamp_;
      phase_ = Phase::FAULT_HOLD;
      return false;
    } else {
      // One slow retry after a pause: a snag can free itself when the cable relaxes.
      if (pending_outcome_ == Outcome::NONE) {
        pending_outcome_ = Outcome::ABORTED_STALL;
        pending_message_ = "stall while hauling in (" + why + "), recovered by a slow retry";
      }
      retry_at_ = t + config_.stall_retry_delay;
      phase_ = Phase::RETRACTING;
    }
  }

  // Slack cable while paying out: the sonde rests on something (the bottom) -> come back up.
  const bool paying_out = phase_ == Phase::DESCENDING || phase_ == Phase::SETTLING ||
                          phase_ == Phase::HOLDING ||
                          (phase_ == Phase::MANUAL && tracker_.state().velocity > 0.0);
  if (paying_out && s.payout > config_.slack_min_payout &&
      tension_ < config_.slack_fraction * config_.sonde_wet_weight) {
    if (slack_since_ < 0.0) slack_since_ = t;
    if (t - slack_since_ >= config_.slack_time) {
      slack_since_ = -1.0;
      resetTracker(s.payout);
      if (phase_ == Phase::MANUAL) {
        finish(Outcome::ABORTED_STALL, "slack cable during the manual move: stopped");
        return false;
      }
      beginRetract(Outcome::ABORTED_STALL, "slack cable: sonde resting on the bottom? retracting");
    }
  } else {
    slack_since_ = -1.0;
  }

  if (t - start_stamp_ > config_.max_cast_time && phase_ != Phase::RETRACTING)
    beginRetract(Outcome::ABORTED_FAULT, "cast time limit exceeded: retracting");
  return true;
}

SpoolCommandOut Profiler::step(const SpoolerInput& spooler) {
  SpoolCommandOut cmd;  // STOP, LED off by default: the safe command
  const double t = spooler.stamp;
  double dt = have_stamp_ ? std::clamp(t - last_stamp_, 0.0, kMaxStep) : 0.0;
  have_stamp_ = true;
  last_stamp_ = t;
  spooler_ = spooler;
  if (spooler.valid && vehicle_.valid)
    estimator_.updatePayout(t, spooler.payout, vehicle_.depth + config_.spooler_depth_offset);
  const HeightEstimate est = estimator_.estimate(t);

  if (!active()) return cmd;
  if (dt <= 0.0) dt = 1e-3;
  if (phase_ != Phase::ICE_PICK_CHECK && !safetyChecks(spooler, dt)) return cmd;

  const double cable_limit = config_.spool.cable_length - config_.cable_reserve;
  switch (phase_) {
    case Phase::ICE_PICK_CHECK: {
      turn_note_.clear();
      const bool stable = vehicle_.valid && vehicle_.ice_picked &&
                          (t - vehicle_.stamp) <= config_.vehicle_timeout &&
                          std::fabs(vehicle_.depth_rate) <= config_.ice_pick_max_depth_rate;
      // A winch that is not ready yet keeps the cast waiting (up to ice_pick_timeout).
      const bool winch_ready = spooler.valid && !spooler.fault;
      if (stable && winch_ready) {
        if (stable_since_ < 0.0) stable_since_ = t;
      } else {
        stable_since_ = -1.0;
      }
      if (stable_since_ >= 0.0 && t - stable_since_ >= config_.ice_pick_stable_time) {
        phase_ = Phase::DESCENDING;
        phase_stamp_ = t;
        resetTracker(spooler.payout);
        result_.start_depth = est.sonde_depth;
      } else if (t - start_stamp_ > config_.ice_pick_timeout) {
        finish(Outcome::ABORTED_FAULT,
               winch_ready ? "ice-pick not confirmed stable within ice_pick_timeout"
                           : "spooler not ready (stale or faulted) within ice_pick_timeout");
      }
      return cmd;
    }
    case Phase::DESCENDING:
    case Phase::HOLDING:
    case Phase::SETTLING: {
      const bool lost =
          est.state == EstimatorState::LOST || est.state == EstimatorState::UNINITIALIZED;
      if (lost) {
        // Stop the descent; give the estimate lost_timeout to come back.
        if (lost_since_ < 0.0) lost_since_ = t;
        phase_ = Phase::HOLDING;
        if (t - lost_since_ > config_.lost_timeout) {
          beginRetract(Outcome::ABORTED_CONFIDENCE,
                       "height estimate lost for longer than lost_timeout: retracting");
          return brake(dt, spooler);
        }
        return brake(dt, spooler);
      }
      lost_since_ = -1.0;
      if (phase_ == Phase::HOLDING) {
        phase_ = Phase::DESCENDING;
        phase_stamp_ = t;
      }
      const bool locked = est.state == EstimatorState::ALTIMETER_LOCKED;
      double speed = goal_.descent_speed;
      if (!locked) speed = std::min(speed, config_.dead_reckoning_speed);
      // Without lock the stop height grows with the uncertainty so the margin stays honest.
      const double h_goal = std::max(
          goal_.target_height, config_.min_clearance + config_.clearance_sigmas * est.height_sigma);
      double target = spooler.payout + (est.height - h_goal);
      const double hard_limit = hardPayoutLimit(est, spooler.payout);
      const double goal_limit = std::min(goal_.max_payout, cable_limit);
      payout_limited_ = target > goal_limit;
      target = std::min(target, goal_limit);
      target = std::max(target, 0.0);
      if (spooler.payout > hard_limit + config_.arrive_tolerance || target > hard_limit) {
        // Inside the hard limit: stop now rather than trust the smooth stop.
        target = std::min(target, hard_limit);
        if (spooler.payout > hard_limit + config_.arrive_tolerance) {
          cmd = brake(dt, spooler);
          if (std::fabs(tracker_.state().velocity) < 1e-3 && phase_ == Phase::DESCENDING) {
            phase_ = Phase::SETTLING;
            phase_stamp_ = t;
          }
          target_payout_ = tracker_.state().position;
          return cmd;
        }
      }
      target_payout_ = target;
      cmd = track(target, speed, dt, spooler);
      const bool arrived = std::fabs(spooler.payout - target) <= config_.arrive_tolerance &&
                           std::fabs(tracker_.state().velocity) < 0.005 &&
                           std::fabs(tracker_.state().position - target) < 0.005;
      if (phase_ == Phase::DESCENDING && arrived) {
        phase_ = Phase::SETTLING;
        phase_stamp_ = t;
      } else if (phase_ == Phase::SETTLING && !arrived &&
                 std::fabs(spooler.payout - target) > 3.0 * config_.arrive_tolerance) {
        phase_ = Phase::DESCENDING;  // the estimate moved: keep going
        phase_stamp_ = t;
      }
      if (phase_ == Phase::SETTLING && t - phase_stamp_ >= config_.settle_time) {
        result_.final_height = est.height;
        result_.final_height_sigma = est.height_sigma;
        result_.final_estimator_state = est.state;
        turn_payout_ = spooler.payout;
        turn_note_.clear();
        if (est.height > goal_.target_height + 2.0 * config_.arrive_tolerance) {
          std::ostringstream os;
          os.precision(3);
          os << "; turned at " << est.height << " m above the bottom instead of "
             << goal_.target_height << " m: height estimate " << toString(est.state)
             << " with sigma " << est.height_sigma << " m kept the safety margin";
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
        phase_stamp_ = t;
      }
      return cmd;
    }
    case Phase::IMAGING: {
      const double target = std::max(0.0, turn_payout_ - config_.imaging_rise);
      target_payout_ = target;
      cmd = track(target, config_.imaging_speed, dt, spooler);
      cmd.led_on = true;
      if (t - phase_stamp_ >= config_.led_warmup && spooler.payout <= next_image_payout_ + 1e-9) {
        cmd.capture_image = true;
        ++result_.images_taken;
        next_image_payout_ -= config_.image_spacing;
      }
      if (tracker_.atRest(1e-3, target) &&
          std::fabs(spooler.payout - target) <= config_.arrive_tolerance) {
        phase_ = Phase::ASCENDING;
        phase_stamp_ = t;
      }
      return cmd;
    }
    case Phase::ASCENDING:
    case Phase::STOWING:
    case Phase::RETRACTING: {
      if (retry_at_ >= 0.0 && t < retry_at_) return brake(dt, spooler);
      const bool retrying = retry_at_ >= 0.0;
      double speed = phase_ == Phase::RETRACTING && pending_outcome_ == Outcome::PREEMPTED
                         ? std::max(goal_.ascent_speed, config_.stow_speed)
                         : goal_.ascent_speed;
      if (speed <= 0.0) speed = config_.default_ascent_speed;
      if (retrying) speed = config_.stow_speed;
      if (spooler.payout < config_.stow_slow_zone) {
        speed = std::min(speed, config_.stow_speed);
        if (phase_ == Phase::ASCENDING) phase_ = Phase::STOWING;
      }
      target_payout_ = 0.0;
      cmd = track(0.0, speed, dt, spooler);
      if (spooler.payout <= config_.stow_tolerance && tracker_.atRest(1e-3, 0.0)) {
        const Outcome outcome =
            pending_outcome_ == Outcome::NONE ? Outcome::SUCCEEDED : pending_outcome_;
        finish(outcome, (pending_outcome_ == Outcome::NONE ? "cast complete, sonde stowed"
                                                           : pending_message_ + "; sonde stowed") +
                            turn_note_);
        return SpoolCommandOut();
      }
      return cmd;
    }
    case Phase::MANUAL: {
      double target = manual_target_;
      if (manual_to_depth_ && est.state != EstimatorState::UNINITIALIZED)
        target = spooler.payout + (manual_depth_ - est.sonde_depth);
      target = std::clamp(target, 0.0, cable_limit);
      const double hard_limit = hardPayoutLimit(est, spooler.payout);
      const bool limited = target > hard_limit;
      if (limited)
        target = std::max(std::min(target, hard_limit), std::min(spooler.payout, target));
      target_payout_ = target;
      double speed = manual_speed_;
      if (est.state != EstimatorState::ALTIMETER_LOCKED && target > spooler.payout)
        speed = std::min(speed, config_.dead_reckoning_speed);
      if (target < config_.stow_slow_zone && spooler.payout < config_.stow_slow_zone)
        speed = std::min(speed, config_.stow_speed);
      cmd = track(target, speed, dt, spooler);
      if (tracker_.atRest(1e-3, target) &&
          std::fabs(spooler.payout - target) <= config_.arrive_tolerance) {
        finish(limited ? Outcome::ABORTED_PAYOUT_LIMIT : Outcome::SUCCEEDED,
               limited ? "manual move stopped at the hard payout limit above the bottom"
                       : "manual move complete");
        return SpoolCommandOut();
      }
      return cmd;
    }
    default:
      return cmd;
  }
}

ProfilerFeedback Profiler::feedback() const {
  ProfilerFeedback f;
  f.phase = phase_;
  f.estimate = estimator_.estimate(last_stamp_);
  f.payout = spooler_.payout;
  f.reference_payout = tracker_.state().position;
  f.target_payout = target_payout_;
  f.tension = tension_;
  f.samples = binner_->samples().size();
  return f;
}

}  // namespace endurance_sonde
