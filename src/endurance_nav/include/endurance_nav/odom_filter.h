// The dead-reckoning Kalman filter in the continuous `odom` frame.
//
// State x = [p (3), v (3), b (3)]: base_link position [m] and velocity [m/s] in odom (ENU axes)
// and the accelerometer bias [m/s^2] in base_link. The AHRS orientation R (base_link -> map) is
// taken as known, so the model is linear (time-varying through R):
//     a = R (f - b) + g,   p' = p + v dt + a dt^2/2,   v' = v + a dt,   b' = b + w_b
// The DVL measures v directly (after the lever-arm and mounting correction done by the caller), a
// pressure sensor measures p.z. With DVL lock, velocity innovations make b observable; without
// it, v is propagated on the accelerometers alone with the estimated bias, so a few seconds (and,
// with growing covariance, a minute) of dropout neither diverge nor produce NaN.
//
// Besides the white accelerometer noise, a horizontal position random walk of variance
// drift_fraction^2 * drift_reference_distance per metre travelled represents the dead-reckoning
// errors nobody estimates (heading-dependent compass deviation, sound-speed changes): about
// drift_fraction of distance after drift_reference_distance. The constant AHRS heading error and
// DVL scale error, which rotate and stretch the track about its start, are states of the USBL
// aiding (usbl_aiding.h), not part of this random walk.
//
// predict() is the hot path (one per AHRS sample): fixed-size 9x9 matrices, the transition's
// block structure exploited, no allocation.
#pragma once

#include <Eigen/Core>

namespace endurance_nav {

struct OdomFilterConfig {
  double accel_noise = 0.02;            // [m/s^2/sqrt(Hz)] white accel + tilt-leak noise density
  double accel_bias_walk = 2e-4;        // [m/s^2/sqrt(s)] bias random walk
  double initial_bias_sigma = 0.03;     // [m/s^2]
  double initial_velocity_sigma = 0.1;  // [m/s]
  double dvl_sigma = 0.003;             // [m/s] constant part of the DVL 1-sigma per axis
  double dvl_sigma_scale = 0.003;       // [-] speed-proportional part
  // [-] 1-sigma DR drift per distance at the reference, beyond the heading and scale errors that
  // UsblAiding estimates as states
  double drift_fraction = 0.0012;
  double drift_reference_distance = 1000.0;  // [m]
  double dvl_gate_chi2 = 16.27;              // 3 dof, 99.9 %
  int dvl_max_rejects = 10;                  // consecutive gate failures before a forced re-lock
  double gravity = 9.80665;                  // [m/s^2]

  void validate() const;  // throws std::invalid_argument naming the field
};

class OdomFilter {
 public:
  using State = Eigen::Matrix<double, 9, 1>;
  using Covariance = Eigen::Matrix<double, 9, 9>;

  explicit OdomFilter(const OdomFilterConfig& config = OdomFilterConfig());

  void reset(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
             const Covariance& covariance, const Eigen::Vector3d& bias = Eigen::Vector3d::Zero());

  /// Propagates by dt [s] with the base_link -> map rotation and the specific force [m/s^2].
  void predict(double dt, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& specific_force);
  /// Adds the covariance of an unknown acceleration of 1-sigma accel_sigma [m/s^2] per axis, held
  /// over an interval of dt [s] that was propagated without a measured force.
  void addUnknownAcceleration(double dt, double accel_sigma);

  /// Fuses a velocity [m/s] in odom with noise covariance r. Returns false when gated out.
  bool updateVelocity(const Eigen::Vector3d& velocity, const Eigen::Matrix3d& r);
  /// Fuses a z [m] measurement with variance [m^2]. Returns false when rejected.
  bool updateZ(double z, double variance);

  /// DVL noise covariance for a measured speed (isotropic, so frame-independent).
  Eigen::Matrix3d dvlNoise(double speed, double inflation = 1.0) const;

  const State& state() const { return x_; }
  const Covariance& covariance() const { return p_; }
  Eigen::Vector3d position() const { return x_.segment<3>(0); }
  Eigen::Vector3d velocity() const { return x_.segment<3>(3); }
  Eigen::Vector3d bias() const { return x_.segment<3>(6); }
  /// Total horizontal distance integrated [m].
  double distance() const { return distance_; }
  int consecutiveDvlRejects() const { return dvl_rejects_; }
  void setState(const State& x, const Covariance& p, double distance);

 private:
  OdomFilterConfig config_;
  State x_;
  Covariance p_;
  double distance_ = 0.0;
  int dvl_rejects_ = 0;
  double q_walk_per_m_;  // [m^2/m] per horizontal axis
};

}  // namespace endurance_nav
