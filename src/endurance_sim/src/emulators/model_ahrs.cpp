#include "endurance_sim/emulators/device_models.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "model_util.h"

namespace endurance_sim {
namespace emulators {

// ------------------------------------------------------------------------------------ AHRS
namespace {

// One step of a first-order Gauss-Markov process of stationary 1-sigma `sigma` and time constant
// `tau` over `dt` (exact discretisation).
double gaussMarkovStep(double x, double dt, double sigma, double tau, std::mt19937& rng) {
  if (!(sigma > 0.0)) {
    return 0.0;
  }
  const double phi = std::exp(-dt / tau);
  return phi * x + gauss(rng, sigma * std::sqrt(std::max(0.0, 1.0 - phi * phi)));
}

}  // namespace

AhrsModel::AhrsModel(const AhrsConfig& config, std::uint32_t seed)
    : config_(config), rng_(seed), systematic_rng_(seed ^ 0x9e3779b9u) {
  gyro_bias_ = Eigen::Vector3d::Constant(config.gyro_bias);
  std::uniform_real_distribution<double> phase(-M_PI, M_PI);
  phase_one_cycle_ = phase(systematic_rng_);
  phase_two_cycle_ = phase(systematic_rng_);
}

double AhrsModel::systematicHeadingError(double time, double yaw) {
  const double level = config_.heading_error_level;
  const double wander_sigma = level * config_.heading_wander;
  if (!started_) {
    // The processes start in their stationary distributions.
    heading_wander_ = gauss(systematic_rng_, wander_sigma);
    for (int i = 0; i < 3; ++i) {
      gyro_bias_wander_[i] = gauss(systematic_rng_, config_.gyro_bias_instability);
    }
    started_ = true;
  } else if (time > last_time_) {
    const double dt = time - last_time_;
    heading_wander_ = gaussMarkovStep(heading_wander_, dt, wander_sigma,
                                      config_.heading_wander_tau, systematic_rng_);
    for (int i = 0; i < 3; ++i) {
      gyro_bias_wander_[i] = gaussMarkovStep(gyro_bias_wander_[i], dt,
                                             config_.gyro_bias_instability, config_.gyro_bias_tau,
                                             systematic_rng_);
    }
  }
  last_time_ = std::max(last_time_, time);
  // Compass deviation is a function of the magnetic heading (clockwise from north); ENU yaw is
  // its negative up to a constant, which the drawn phases absorb.
  return config_.heading_bias +
         level * (config_.heading_deviation_one_cycle * std::sin(yaw + phase_one_cycle_) +
                  config_.heading_deviation_two_cycle * std::sin(2.0 * yaw + phase_two_cycle_)) +
         heading_wander_;
}

mip::AhrsSample AhrsModel::sample(const Truth& truth) {
  // Measured attitude: heading bias and noise about the map vertical, roll/pitch noise about the
  // body axes.
  const double heading_error =
      systematicHeadingError(truth.time, yawOf(truth.state.orientation));
  const Eigen::Quaterniond q_meas =
      Eigen::AngleAxisd(heading_error + gauss(rng_, config_.heading_noise),
                        Eigen::Vector3d::UnitZ()) *
      truth.state.orientation *
      Eigen::AngleAxisd(gauss(rng_, config_.attitude_noise), Eigen::Vector3d::UnitX()) *
      Eigen::AngleAxisd(gauss(rng_, config_.attitude_noise), Eigen::Vector3d::UnitY());
  // MIP reports the FRD sensor frame in NED: R_ned_frd = R_ned_enu * R_enu_flu * R_flu_frd.
  Eigen::Matrix3d ned_from_enu;
  ned_from_enu << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Eigen::Matrix3d flu_to_frd = Eigen::Vector3d(1, -1, -1).asDiagonal();
  Eigen::Quaterniond q_ned(ned_from_enu * q_meas.toRotationMatrix() * flu_to_frd);
  q_ned.normalize();
  if (q_ned.w() < 0.0) {
    q_ned.coeffs() = -q_ned.coeffs();
  }
  const Eigen::Vector3d gyro = flu_to_frd * (truth.state.angular_velocity + gyro_bias_ + gyro_bias_wander_ +
                                             Eigen::Vector3d(gauss(rng_, config_.gyro_noise),
                                                             gauss(rng_, config_.gyro_noise),
                                                             gauss(rng_, config_.gyro_noise)));
  const Eigen::Vector3d accel =
      flu_to_frd * (truth.specific_force + Eigen::Vector3d(gauss(rng_, config_.accel_noise),
                                                           gauss(rng_, config_.accel_noise),
                                                           gauss(rng_, config_.accel_noise)));
  mip::AhrsSample s;
  s.has_quaternion = true;
  s.quaternion = {q_ned.w(), q_ned.x(), q_ned.y(), q_ned.z()};
  s.has_gyro = true;
  s.gyro = {gyro.x(), gyro.y(), gyro.z()};
  s.has_accel = true;
  s.accel = {accel.x(), accel.y(), accel.z()};
  s.has_internal_time = true;
  // Time since power-up = sim time; the tick counter wraps as the real one does.
  const double ticks = std::floor(truth.time / mip::kInternalTickSeconds);
  s.internal_ticks = static_cast<std::uint32_t>(std::fmod(ticks, 4294967296.0));
  s.internal_time = s.internal_ticks * mip::kInternalTickSeconds;
  return s;
}

}  // namespace emulators
}  // namespace endurance_sim
