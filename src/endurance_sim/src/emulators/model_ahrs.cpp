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
AhrsModel::AhrsModel(const AhrsConfig& config, std::uint32_t seed) : config_(config), rng_(seed) {
  gyro_bias_ = Eigen::Vector3d::Constant(config.gyro_bias);
}

mip::AhrsSample AhrsModel::sample(const Truth& truth) {
  // Measured attitude: heading bias and noise about the map vertical, roll/pitch noise about the
  // body axes.
  const Eigen::Quaterniond q_meas =
      Eigen::AngleAxisd(config_.heading_bias + gauss(rng_, config_.heading_noise),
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
  const Eigen::Vector3d gyro = flu_to_frd * (truth.state.angular_velocity + gyro_bias_ +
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
