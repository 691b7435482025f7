#include "endurance_sonde/height_estimator.h"

#include "endurance_common/params.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace endurance_sonde {
const char* toString(EstimatorState state) {
  switch (state) {
    case EstimatorState::UNINITIALIZED:
      return "UNINITIALIZED";
    case EstimatorState::ALTIMETER_LOCKED:
      return "ALTIMETER_LOCKED";
    case EstimatorState::DEAD_RECKONING_ON_BOTTOM_ESTIMATE:
      return "DEAD_RECKONING_ON_BOTTOM_ESTIMATE";
    case EstimatorState::DEAD_RECKONING_ON_PRIOR:
      return "DEAD_RECKONING_ON_PRIOR";
    case EstimatorState::LOST:
      return "LOST";
  }
  return "UNKNOWN";
}

std::string validateEstimatorConfig(const EstimatorConfig& c) {
  return endurance_common::firstViolation(
      {
          {"pressure_sigma", c.pressure_sigma, 1e-4, 10.0},
          {"altimeter_sigma", c.altimeter_sigma, 1e-4, 10.0},
          {"altimeter_sigma_per_m", c.altimeter_sigma_per_m, 0.0, 1.0},
          {"altimeter_min_range", c.altimeter_min_range, 0.0, 10.0},
          {"altimeter_max_range", c.altimeter_max_range, c.altimeter_min_range + 1e-3, 1000.0},
          {"altimeter_offset", c.altimeter_offset, -5.0, 5.0},
          {"payout_scale_sigma", c.payout_scale_sigma, 0.0, 1.0},
          {"payout_depth_sigma", c.payout_depth_sigma, 1e-3, 100.0},
          {"payout_depth_sigma_per_m", c.payout_depth_sigma_per_m, 0.0, 1.0},
          {"pressure_stale_time", c.pressure_stale_time, 0.01, 100.0},
          {"sonde_process_sigma", c.sonde_process_sigma, 0.0, 10.0},
          {"bottom_process_sigma", c.bottom_process_sigma, 0.0, 10.0},
          {"gate_sigma", c.gate_sigma, 1.0, 100.0},
          {"gate_floor", c.gate_floor, 0.0, 10.0},
          {"reacquire_count", static_cast<double>(c.reacquire_count), 2.0, 100.0},
          {"reacquire_spread", c.reacquire_spread, 1e-3, 10.0},
          {"reacquire_window", c.reacquire_window, 0.1, 100.0},
          {"reacquire_min_span", c.reacquire_min_span, 0.0, c.reacquire_window},
          {"reacquire_min_motion", c.reacquire_min_motion, 0.0, 10.0},
          {"near_field_range", c.near_field_range, 0.0, 100.0},
          {"lock_timeout", c.lock_timeout, 0.01, 100.0},
          {"max_height_sigma", c.max_height_sigma, 0.01, 100.0},
          {"max_stamp_lag", c.max_stamp_lag, 0.0, 100.0},
          {"min_submergence", c.min_submergence, -10.0, 100.0},
      },
      "estimator parameter ");
}

HeightEstimator::HeightEstimator(const EstimatorConfig& config) : config_(config) {}

void HeightEstimator::reset() {
  const EstimatorConfig config = config_;
  *this = HeightEstimator(config);
}

void HeightEstimator::predictTo(double stamp) {
  const double dt = stamp - stamp_;
  if (dt > 0.0) {
    p_zz_ += config_.sonde_process_sigma * config_.sonde_process_sigma * dt;
    p_bb_ += config_.bottom_process_sigma * config_.bottom_process_sigma * dt;
    stamp_ = stamp;
  }
}

void HeightEstimator::setBottomPrior(double stamp, double bottom_depth, double sigma,
                                     BottomSource source) {
  if (!std::isfinite(bottom_depth) || !std::isfinite(sigma) || sigma <= 0.0 || ever_locked_) return;
  predictTo(stamp);
  b_ = bottom_depth;
  p_bb_ = sigma * sigma;
  p_zb_ = 0.0;
  have_bottom_ = true;
  bottom_source_ = source;
}

void HeightEstimator::updateDepth(double z, double variance) {
  if (!have_depth_) {
    z_ = z;
    p_zz_ = variance;
    p_zb_ = 0.0;
    have_depth_ = true;
    return;
  }
  // H = [1 0]
  const double s = p_zz_ + variance;
  const double k_z = p_zz_ / s;
  const double k_b = p_zb_ / s;
  const double nu = z - z_;
  z_ += k_z * nu;
  b_ += k_b * nu;
  const double p_zz = (1.0 - k_z) * p_zz_;
  const double p_zb = (1.0 - k_z) * p_zb_;
  const double p_bb = p_bb_ - k_b * p_zb_;
  p_zz_ = p_zz;
  p_zb_ = p_zb;
  p_bb_ = p_bb;
}

void HeightEstimator::updatePayout(double stamp, double payout, double spooler_depth) {
  if (!std::isfinite(payout) || !std::isfinite(spooler_depth)) return;
  predictTo(stamp);
  if (have_payout_ && have_depth_) {
    const double dp = payout - last_payout_;
    z_ += dp;
    p_zz_ += std::pow(config_.payout_scale_sigma * dp, 2);
  }
  last_payout_ = payout;
  have_payout_ = true;
  if (stamp - last_pressure_stamp_ > config_.pressure_stale_time) {
    const double sigma =
        config_.payout_depth_sigma + config_.payout_depth_sigma_per_m * std::fabs(payout);
    const double z = spooler_depth + payout;
    // Only as a bound: an update that would be weaker than what we already know is skipped so
    // that a correlated error source is not counted again at every step.
    if (!have_depth_ || p_zz_ > sigma * sigma) updateDepth(z, sigma * sigma);
  }
}

bool HeightEstimator::stale(double stamp) {
  // A stamp well behind the filter (clock glitch, a late queue) is dropped, not replayed.
  if (have_depth_ && stamp < stamp_ - config_.max_stamp_lag) {
    ++stale_;
    return true;
  }
  return false;
}

void HeightEstimator::updatePressure(double stamp, double depth) {
  if (!std::isfinite(depth) || !std::isfinite(stamp) || stale(stamp)) return;
  predictTo(stamp);
  updateDepth(depth, config_.pressure_sigma * config_.pressure_sigma);
  last_pressure_stamp_ = stamp;
}

AltimeterVerdict HeightEstimator::updateAltimeter(double stamp, double range, bool valid) {
  if (!valid || !std::isfinite(range) || range < config_.altimeter_min_range ||
      range >= config_.altimeter_max_range) {
    ++dropouts_;
    return AltimeterVerdict::DROPOUT;
  }
  if (!have_depth_) return AltimeterVerdict::NOT_READY;
  if (!std::isfinite(stamp) || stale(stamp)) return AltimeterVerdict::STALE;
  // Out of the water (or in the surface clutter) the altimeter sees nothing meaningful.
  if (z_ < config_.min_submergence) return AltimeterVerdict::NOT_READY;
  predictTo(stamp);
  const double sigma_r = config_.altimeter_sigma + config_.altimeter_sigma_per_m * range;
  const double r_var = sigma_r * sigma_r;
  const double implied_bottom = z_ + config_.altimeter_offset + range;

  if (have_bottom_) {
    // h = b - z - offset, H = [-1 1]
    const double nu = range - (b_ - z_ - config_.altimeter_offset);
    const double s = p_zz_ + p_bb_ - 2.0 * p_zb_ + r_var;
    const double gate = std::max(config_.gate_sigma * std::sqrt(s), config_.gate_floor);
    if (std::fabs(nu) <= gate) {
      const double k_z = (p_zb_ - p_zz_) / s;
      const double k_b = (p_bb_ - p_zb_) / s;
      z_ += k_z * nu;
      b_ += k_b * nu;
      // P = P - K S K^T
      const double p_zz = p_zz_ - k_z * k_z * s;
      const double p_zb = p_zb_ - k_z * k_b * s;
      const double p_bb = p_bb_ - k_b * k_b * s;
      p_zz_ = p_zz;
      p_zb_ = p_zb;
      p_bb_ = p_bb;
      last_altimeter_stamp_ = stamp;
      ever_locked_ = true;
      bottom_source_ = BottomSource::ALTIMETER;
      candidates_.clear();
      ++accepted_;
      return AltimeterVerdict::ACCEPTED;
    }
  }

  // Out of the gate (or no bottom yet): keep it as a candidate. The most recent run of mutually
  // consistent candidates means the bottom really is elsewhere (prior off, slope) rather than a
  // spurious echo only if it lasted long enough and the sonde moved meanwhile: an echo from
  // something travelling with the sonde (frame, bubbles at the surface, the cable) keeps a
  // constant range, so its implied bottom moves with the sonde and never stays consistent.
  candidates_.push_back({stamp, implied_bottom, z_});
  while (!candidates_.empty() && stamp - candidates_.front().stamp > config_.reacquire_window)
    candidates_.pop_front();
  double lo = implied_bottom;
  double hi = implied_bottom;
  double z_lo = z_;
  double z_hi = z_;
  double sum = 0.0;
  int n = 0;
  double first_stamp = stamp;
  for (auto it = candidates_.rbegin(); it != candidates_.rend(); ++it) {
    const double new_lo = std::min(lo, it->bottom);
    const double new_hi = std::max(hi, it->bottom);
    if (new_hi - new_lo > config_.reacquire_spread) break;
    lo = new_lo;
    hi = new_hi;
    z_lo = std::min(z_lo, it->sonde_depth);
    z_hi = std::max(z_hi, it->sonde_depth);
    sum += it->bottom;
    first_stamp = it->stamp;
    ++n;
  }
  const double mean = n > 0 ? sum / n : implied_bottom;
  // Without motion only a shallower bottom beyond the near field is believed: a stationary
  // multipath echo (twice the range) would otherwise pull the bottom deeper, the unsafe way.
  // An echo travelling with the sonde has an implied bottom that moves as much as the sonde:
  // the sonde must have moved clearly more than the candidates' spread.
  const bool moved = z_hi - z_lo >= config_.reacquire_min_motion && z_hi - z_lo >= 2.0 * (hi - lo);
  // With no bottom at all yet (no prior), a steady far echo is the best there is: take it, or
  // a sonde held still for lack of an estimate could never start.
  const bool far = mean - z_ - config_.altimeter_offset >= config_.near_field_range;
  const bool shallower_far = far && (!have_bottom_ || mean < b_);
  if (n >= config_.reacquire_count && stamp - first_stamp >= config_.reacquire_min_span &&
      (moved || shallower_far)) {
    const double spread_var = std::pow((hi - lo) / 2.0, 2);
    b_ = mean;
    p_bb_ = p_zz_ + r_var + spread_var;
    p_zb_ = p_zz_;  // b was derived from z
    have_bottom_ = true;
    ever_locked_ = true;
    bottom_source_ = BottomSource::ALTIMETER;
    last_altimeter_stamp_ = stamp;
    candidates_.clear();
    ++accepted_;
    return AltimeterVerdict::REACQUIRED;
  }
  ++rejected_;
  return AltimeterVerdict::REJECTED_GATE;
}

HeightEstimate HeightEstimator::estimate(double stamp) const {
  HeightEstimate e;
  e.stamp = stamp;
  e.accepted_returns = accepted_;
  e.rejected_returns = rejected_;
  e.dropouts = dropouts_;
  e.stale_measurements = stale_;
  e.bottom_source = bottom_source_;
  if (!have_depth_) return e;
  // Propagate the covariance to the query time without changing the filter.
  const double dt = std::max(0.0, stamp - stamp_);
  const double p_zz = p_zz_ + config_.sonde_process_sigma * config_.sonde_process_sigma * dt;
  const double p_bb = p_bb_ + config_.bottom_process_sigma * config_.bottom_process_sigma * dt;
  e.sonde_depth = z_;
  e.sonde_depth_sigma = std::sqrt(std::max(0.0, p_zz));
  e.time_since_altimeter = stamp - last_altimeter_stamp_;
  if (!have_bottom_) {
    e.state = EstimatorState::LOST;
    return e;
  }
  e.bottom_depth = b_;
  e.bottom_depth_sigma = std::sqrt(std::max(0.0, p_bb));
  e.height = b_ - z_ - config_.altimeter_offset;
  e.height_sigma = std::sqrt(std::max(0.0, p_zz + p_bb - 2.0 * p_zb_));
  if (e.height_sigma > config_.max_height_sigma)
    e.state = EstimatorState::LOST;
  else if (ever_locked_ && e.time_since_altimeter <= config_.lock_timeout)
    e.state = EstimatorState::ALTIMETER_LOCKED;
  else if (ever_locked_)
    e.state = EstimatorState::DEAD_RECKONING_ON_BOTTOM_ESTIMATE;
  else
    e.state = EstimatorState::DEAD_RECKONING_ON_PRIOR;
  return e;
}

}  // namespace endurance_sonde
