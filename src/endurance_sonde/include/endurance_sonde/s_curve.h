// Jerk-limited (S-curve) motion: an exact 7-segment rest-to-rest profile for a planned move, and an
// online jerk-limited tracker for targets that move while the cable is running (the descent target
// follows the height estimate).
#pragma once

#include <array>
#include <string>

namespace endurance_sonde {
struct MotionLimits {
  double max_velocity = 0.5;      // [m/s]
  double max_acceleration = 0.2;  // [m/s^2]
  double max_jerk = 0.5;          // [m/s^3]
};

// Empty string when valid, otherwise a message naming the field and the allowed range.
std::string validateMotionLimits(const MotionLimits& limits);

struct MotionState {
  double position = 0.0;      // [m]
  double velocity = 0.0;      // [m/s]
  double acceleration = 0.0;  // [m/s^2]
  double jerk = 0.0;          // [m/s^3]
};

// Distance needed to go from rest to `velocity` (or back to rest) along a jerk-limited ramp.
double rampDistance(double velocity, const MotionLimits& limits);
// Inverse of rampDistance: the highest velocity from which a jerk-limited stop fits in `distance`.
double velocityForStopDistance(double distance, const MotionLimits& limits);

// Time-optimal rest-to-rest move from `start` to `goal` under velocity, acceleration and jerk
// limits. Short moves that cannot reach the cruise velocity (or even the acceleration limit) get
// a lower peak velocity; the profile then has no cruise (and possibly no constant-acceleration)
// segment.
class SCurveProfile {
 public:
  SCurveProfile() = default;
  // Throws std::invalid_argument on bad limits or non-finite endpoints.
  SCurveProfile(double start, double goal, const MotionLimits& limits);

  double duration() const { return duration_; }           // [s]
  double peakVelocity() const { return peak_velocity_; }  // [m/s], magnitude
  bool reachesCruise() const { return reaches_cruise_; }
  // State at time t [s] since the start; clamps to the endpoints outside [0, duration()].
  MotionState sample(double t) const;

 private:
  struct Segment {
    double start_time = 0.0;  // [s]
    double duration = 0.0;    // [s]
    double jerk = 0.0;        // [m/s^3] signed, in the move direction
    MotionState initial;      // state at start_time, in the move direction
  };

  double start_ = 0.0;
  double goal_ = 0.0;
  double direction_ = 1.0;
  double duration_ = 0.0;
  double peak_velocity_ = 0.0;
  bool reaches_cruise_ = false;
  std::array<Segment, 7> segments_{};
};

// Where a time-optimal jerk-limited stop from `state` comes to rest (velocity and acceleration 0).
double stopPosition(const MotionState& state, const MotionLimits& limits);

// Online jerk-limited tracker: each step moves a reference (position, velocity, acceleration)
// toward a target position that may change at any time, never exceeding the speed limit of that
// step (which may also change: a confidence drop slows the descent smoothly), the acceleration
// limit or the jerk limit. Each step applies the largest jerk whose time-optimal stop still ends
// at or before the target, so the reference arrives without overshoot.
class JerkLimitedTracker {
 public:
  explicit JerkLimitedTracker(const MotionLimits& limits = MotionLimits());

  void setLimits(const MotionLimits& limits) { limits_ = limits; }
  const MotionLimits& limits() const { return limits_; }
  void reset(double position, double velocity = 0.0, double acceleration = 0.0);
  // Advance by dt [s] toward `target` [m] with |velocity| <= speed_limit [m/s].
  const MotionState& step(double target, double speed_limit, double dt);
  // Stop as fast as the limits allow (the target becomes wherever the braking ends).
  const MotionState& stepBrake(double dt);
  const MotionState& state() const { return state_; }
  // Distance the reference still travels if braking starts now.
  double brakingDistance() const;
  bool atRest(double position_tolerance, double target) const;

 private:
  void integrate(double jerk, double dt);

  MotionLimits limits_;
  MotionState state_;
};

}  // namespace endurance_sonde
