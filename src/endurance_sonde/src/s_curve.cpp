#include "endurance_sonde/s_curve.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace endurance_sonde {
namespace {
MotionState advance(const MotionState& s, double jerk, double t) {
  MotionState out;
  out.jerk = jerk;
  out.acceleration = s.acceleration + jerk * t;
  out.velocity = s.velocity + s.acceleration * t + 0.5 * jerk * t * t;
  out.position =
      s.position + s.velocity * t + 0.5 * s.acceleration * t * t + jerk * t * t * t / 6.0;
  return out;
}

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

std::string validateMotionLimits(const MotionLimits& limits) {
  std::ostringstream os;
  if (!positiveFinite(limits.max_velocity) || limits.max_velocity > 10.0)
    os << "motion limit 'max_velocity' = " << limits.max_velocity << " m/s outside (0, 10]";
  else if (!positiveFinite(limits.max_acceleration) || limits.max_acceleration > 100.0)
    os << "motion limit 'max_acceleration' = " << limits.max_acceleration
       << " m/s^2 outside (0, 100]";
  else if (!positiveFinite(limits.max_jerk) || limits.max_jerk > 1000.0)
    os << "motion limit 'max_jerk' = " << limits.max_jerk << " m/s^3 outside (0, 1000]";
  return os.str();
}

double rampDistance(double velocity, const MotionLimits& l) {
  const double v = std::fabs(velocity);
  const double a = l.max_acceleration;
  const double j = l.max_jerk;
  if (v * j >= a * a) return 0.5 * v * (v / a + a / j);  // jerk, constant acceleration, jerk
  return v * std::sqrt(v / j);  // two jerk segments, peak acceleration sqrt(v j)
}

double velocityForStopDistance(double distance, const MotionLimits& l) {
  if (!(distance > 0.0)) return 0.0;
  const double a = l.max_acceleration;
  const double j = l.max_jerk;
  // Triangular acceleration: d = v^1.5 / sqrt(j).
  const double v_tri = std::cbrt(distance * distance * j);
  if (v_tri * j <= a * a) return v_tri;
  // Trapezoidal acceleration: v^2 / a + v a / j - 2 d = 0.
  return 0.5 * a * (-a / j + std::sqrt(a * a / (j * j) + 8.0 * distance / a));
}

SCurveProfile::SCurveProfile(double start, double goal, const MotionLimits& limits)
    : start_(start), goal_(goal) {
  const std::string error = validateMotionLimits(limits);
  if (!error.empty()) throw std::invalid_argument(error);
  if (!std::isfinite(start) || !std::isfinite(goal))
    throw std::invalid_argument("S-curve endpoints must be finite");
  const double distance = std::fabs(goal - start);
  direction_ = goal >= start ? 1.0 : -1.0;
  if (distance == 0.0) return;
  const double a = limits.max_acceleration;
  const double j = limits.max_jerk;

  double v_peak = limits.max_velocity;
  double cruise_time = 0.0;
  if (2.0 * rampDistance(v_peak, limits) <= distance) {
    cruise_time = (distance - 2.0 * rampDistance(v_peak, limits)) / v_peak;
    reaches_cruise_ = true;
  } else {
    v_peak = velocityForStopDistance(0.5 * distance, limits);
  }
  peak_velocity_ = v_peak;
  double jerk_time;
  double const_accel_time;
  if (v_peak * j >= a * a) {
    jerk_time = a / j;
    const_accel_time = v_peak / a - a / j;
  } else {
    jerk_time = std::sqrt(v_peak / j);
    const_accel_time = 0.0;
  }
  const std::array<double, 7> durations = {jerk_time, const_accel_time, jerk_time, cruise_time,
                                           jerk_time, const_accel_time, jerk_time};
  const std::array<double, 7> jerks = {j, 0.0, -j, 0.0, -j, 0.0, j};
  MotionState s;
  double t = 0.0;
  for (size_t i = 0; i < segments_.size(); ++i) {
    segments_[i].start_time = t;
    segments_[i].duration = durations[i];
    segments_[i].jerk = jerks[i];
    segments_[i].initial = s;
    s = advance(s, jerks[i], durations[i]);
    // The constant segments must start exactly at zero acceleration / the peak velocity.
    if (i == 2 || i == 6) s.acceleration = 0.0;
    t += durations[i];
  }
  duration_ = t;
}

MotionState SCurveProfile::sample(double t) const {
  MotionState out;
  if (duration_ <= 0.0 || t >= duration_) {
    out.position = goal_;
    return out;
  }
  if (t <= 0.0) {
    out.position = start_;
    return out;
  }
  size_t i = 0;
  while (i + 1 < segments_.size() && t >= segments_[i + 1].start_time) ++i;
  const Segment& seg = segments_[i];
  const MotionState local = advance(seg.initial, seg.jerk, t - seg.start_time);
  out.position = start_ + direction_ * local.position;
  out.velocity = direction_ * std::max(0.0, local.velocity);
  out.acceleration = direction_ * local.acceleration;
  out.jerk = direction_ * local.jerk;
  return out;
}

JerkLimitedTracker::JerkLimitedTracker(const MotionLimits& limits) : limits_(limits) {}

void JerkLimitedTracker::reset(double position, double velocity, double acceleration) {
  state_ = MotionState();
  state_.position = position;
  state_.velocity = velocity;
  state_.acceleration = acceleration;
}

void JerkLimitedTracker::integrate(double jerk, double dt) {
  const double a = limits_.max_acceleration;
  // Keep the acceleration inside its limit exactly: shorten the jerk phase within the step.
  double a_next = state_.acceleration + jerk * dt;
  if (a_next > a || a_next < -a) {
    const double bound = a_next > a ? a : -a;
    const double t1 = jerk != 0.0 ? std::clamp((bound - state_.acceleration) / jerk, 0.0, dt) : 0.0;
    state_ = advance(state_, jerk, t1);
    state_.acceleration = bound;
    state_ = advance(state_, 0.0, dt - t1);
    state_.jerk = jerk;
    return;
  }
  state_ = advance(state_, jerk, dt);
}

double stopPosition(const MotionState& state, const MotionLimits& limits) {
  const double j = limits.max_jerk;
  const double a_max = limits.max_acceleration;
  // Work on the side where the velocity left after unwinding the acceleration is >= 0.
  const double v_eff =
      state.velocity + state.acceleration * std::fabs(state.acceleration) / (2 * j);
  const double sign = v_eff >= 0.0 ? 1.0 : -1.0;
  MotionState s;
  s.position = sign * state.position;
  s.velocity = sign * state.velocity;
  s.acceleration = std::clamp(sign * state.acceleration, -a_max, a_max);
  // Time-optimal stop: jerk -j down to -a_peak, hold, jerk +j back to zero acceleration.
  double a_peak = std::sqrt(std::max(0.0, j * s.velocity + 0.5 * s.acceleration * s.acceleration));
  double hold = 0.0;
  if (a_peak > a_max) {
    hold = (s.velocity + s.acceleration * s.acceleration / (2 * j) - a_max * a_max / j) / a_max;
    a_peak = a_max;
  }
  const double t1 = std::max(0.0, (s.acceleration + a_peak) / j);
  s = advance(s, -j, t1);
  s = advance(s, 0.0, std::max(0.0, hold));
  s = advance(s, j, a_peak / j);
  return sign * s.position;
}

const MotionState& JerkLimitedTracker::step(double target, double speed_limit, double dt) {
  if (!(dt > 0.0) || !std::isfinite(target)) return state_;
  if (std::fabs(target - state_.position) < 1e-4 && std::fabs(state_.velocity) < 1e-3 &&
      std::fabs(state_.acceleration) < 1e-2) {
    // Arrival: snap the last tenth of a millimetre at rest (the reference is a command).
    reset(target);
    return state_;
  }
  const double v_lim = std::max(0.0, std::min(speed_limit, limits_.max_velocity));
  const double j = limits_.max_jerk;
  const double dir = target >= stopPosition(state_, limits_) ? 1.0 : -1.0;
  const double goal = dir * target;
  // In the direction of the target, both constraints grow monotonically with the jerk applied
  // over this step: (1) the velocity reached once the acceleration is unwound stays within the
  // speed limit, (2) the time-optimal stop still ends at or before the target. The largest jerk
  // meeting both is applied; when none does, the hardest braking jerk.
  auto after = [&](double jerk_dir) {
    JerkLimitedTracker probe(*this);
    probe.integrate(dir * jerk_dir, dt);
    return probe.state_;
  };
  auto speedOk = [&](double jerk_dir) {
    const MotionState s = after(jerk_dir);
    const double v = dir * s.velocity;
    const double a = dir * s.acceleration;
    return v + a * std::fabs(a) / (2.0 * j) <= v_lim;
  };
  auto stopOk = [&](double jerk_dir) {
    return dir * stopPosition(after(jerk_dir), limits_) <= goal;
  };
  auto largest = [&](const auto& ok) {
    if (ok(j)) return j;
    if (!ok(-j)) return -j;
    double lo = -j;
    double hi = j;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (ok(mid))
        lo = mid;
      else
        hi = mid;
    }
    return lo;
  };
  const double best = std::min(largest(speedOk), largest(stopOk));
  integrate(dir * best, dt);
  return state_;
}

const MotionState& JerkLimitedTracker::stepBrake(double dt) {
  if (!(dt > 0.0)) return state_;
  const double v = state_.velocity;
  const double a_des = -std::copysign(
      std::min(limits_.max_acceleration, std::sqrt(2.0 * limits_.max_jerk * std::fabs(v))), v);
  const double jerk =
      std::clamp((a_des - state_.acceleration) / dt, -limits_.max_jerk, limits_.max_jerk);
  integrate(jerk, dt);
  if (std::fabs(state_.velocity) < 1e-3 && std::fabs(state_.acceleration) < 1e-2)
    reset(state_.position);
  return state_;
}

double JerkLimitedTracker::brakingDistance() const {
  return std::fabs(stopPosition(state_, limits_) - state_.position);
}

bool JerkLimitedTracker::atRest(double position_tolerance, double target) const {
  return std::fabs(state_.position - target) <= position_tolerance &&
         std::fabs(state_.velocity) < 1e-3;
}

}  // namespace endurance_sonde
