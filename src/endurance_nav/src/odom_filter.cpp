#include "endurance_nav/odom_filter.h"

#include <endurance_common/params.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <stdexcept>
#include <string>

namespace endurance_nav {

using endurance_common::checkRange;

void OdomFilterConfig::validate() const {
  checkRange("odom accel_noise", accel_noise, 1e-6, 10.0, "m/s^2/sqrt(Hz)");
  checkRange("odom accel_bias_walk", accel_bias_walk, 0.0, 1.0, "m/s^2/sqrt(s)");
  checkRange("odom initial_bias_sigma", initial_bias_sigma, 0.0, 10.0, "m/s^2");
  checkRange("odom initial_velocity_sigma", initial_velocity_sigma, 1e-6, 10.0, "m/s");
  checkRange("odom dvl_sigma", dvl_sigma, 1e-6, 1.0, "m/s");
  checkRange("odom dvl_sigma_scale", dvl_sigma_scale, 0.0, 0.5);
  checkRange("odom drift_fraction", drift_fraction, 0.0, 0.5);
  checkRange("odom drift_reference_distance", drift_reference_distance, 1.0, 1e6, "m");
  checkRange("odom dvl_gate_chi2", dvl_gate_chi2, 1.0, 1e6);
  checkRange("odom dvl_max_rejects", dvl_max_rejects, 1.0, 1e6);
  checkRange("odom gravity", gravity, 9.7, 9.9, "m/s^2");
}

OdomFilter::OdomFilter(const OdomFilterConfig& config) : config_(config) {
  config_.validate();
  // Horizontal radial variance grows by drift_fraction^2 * reference per metre; half per axis.
  q_walk_per_m_ =
      0.5 * config_.drift_fraction * config_.drift_fraction * config_.drift_reference_distance;
  Covariance p = Covariance::Zero();
  p.block<3, 3>(0, 0).diagonal().setConstant(1.0);
  p.block<3, 3>(3, 3).diagonal().setConstant(config_.initial_velocity_sigma *
                                             config_.initial_velocity_sigma);
  p.block<3, 3>(6, 6).diagonal().setConstant(config_.initial_bias_sigma *
                                             config_.initial_bias_sigma);
  reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), p);
}

void OdomFilter::reset(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                       const Covariance& covariance, const Eigen::Vector3d& bias) {
  x_.segment<3>(0) = position;
  x_.segment<3>(3) = velocity;
  x_.segment<3>(6) = bias;
  p_ = covariance;
  distance_ = 0.0;
  dvl_rejects_ = 0;
}

void OdomFilter::setState(const State& x, const Covariance& p, double distance) {
  x_ = x;
  p_ = p;
  distance_ = distance;
  dvl_rejects_ = 0;
}

void OdomFilter::predict(double dt, const Eigen::Matrix3d& rotation,
                         const Eigen::Vector3d& specific_force) {
  if (!(dt > 0.0)) return;
  const Eigen::Vector3d accel =
      rotation * (specific_force - x_.segment<3>(6)) + Eigen::Vector3d(0.0, 0.0, -config_.gravity);
  const double speed_xy = std::hypot(x_(3), x_(4));
  x_.segment<3>(0) += x_.segment<3>(3) * dt + 0.5 * dt * dt * accel;
  x_.segment<3>(3) += accel * dt;
  distance_ += speed_xy * dt;

  // F = [I dt*I M; 0 I N; 0 0 I] with M = -dt^2/2 R, N = -dt R. P <- F P F^T by blocks: first
  // rows (T = F P), then columns (T F^T); ~330 multiply-adds instead of 2 x 729.
  const Eigen::Matrix3d m = -0.5 * dt * dt * rotation;
  const Eigen::Matrix3d n = -dt * rotation;
  const Eigen::Matrix<double, 3, 9> rows_b = p_.block<3, 9>(6, 0);
  p_.block<3, 9>(0, 0) += dt * p_.block<3, 9>(3, 0) + m * rows_b;
  p_.block<3, 9>(3, 0) += n * rows_b;
  const Eigen::Matrix<double, 9, 3> cols_b = p_.block<9, 3>(0, 6);
  p_.block<9, 3>(0, 0) += dt * p_.block<9, 3>(0, 3) + cols_b * m.transpose();
  p_.block<9, 3>(0, 3) += cols_b * n.transpose();

  const double qa = config_.accel_noise * config_.accel_noise;
  const double q_pp = qa * dt * dt * dt / 3.0;
  const double q_pv = qa * dt * dt / 2.0;
  const double q_vv = qa * dt;
  const double q_bb = config_.accel_bias_walk * config_.accel_bias_walk * dt;
  const double q_walk = q_walk_per_m_ * speed_xy * dt;
  for (int i = 0; i < 3; ++i) {
    p_(i, i) += q_pp + (i < 2 ? q_walk : 0.0);
    p_(i, i + 3) += q_pv;
    p_(i + 3, i) += q_pv;
    p_(i + 3, i + 3) += q_vv;
    p_(i + 6, i + 6) += q_bb;
  }
}

void OdomFilter::addUnknownAcceleration(double dt, double accel_sigma) {
  if (!(dt > 0.0) || !(accel_sigma > 0.0)) return;
  // One acceleration a, constant over the interval: dv = a dt, dp = a dt^2 / 2.
  const double qa = accel_sigma * accel_sigma;
  for (int i = 0; i < 3; ++i) {
    p_(i, i) += qa * dt * dt * dt * dt / 4.0;
    p_(i, i + 3) += qa * dt * dt * dt / 2.0;
    p_(i + 3, i) += qa * dt * dt * dt / 2.0;
    p_(i + 3, i + 3) += qa * dt * dt;
  }
}

Eigen::Matrix3d OdomFilter::dvlNoise(double speed, double inflation) const {
  const double sigma = (config_.dvl_sigma + config_.dvl_sigma_scale * std::abs(speed)) * inflation;
  return Eigen::Matrix3d::Identity() * sigma * sigma;
}

bool OdomFilter::updateVelocity(const Eigen::Vector3d& velocity, const Eigen::Matrix3d& r) {
  if (!velocity.allFinite() || !r.allFinite()) return false;
  const Eigen::Vector3d innovation = velocity - x_.segment<3>(3);
  const Eigen::Matrix3d s = p_.block<3, 3>(3, 3) + r;
  const Eigen::LLT<Eigen::Matrix3d> llt(s);
  if (llt.info() != Eigen::Success) return false;
  const double d2 = innovation.dot(llt.solve(innovation));
  if (d2 > config_.dvl_gate_chi2) {
    // A bubble cloud or a fish gives isolated outliers; a run of rejections means the estimate is
    // the one that is wrong (after a long dropout), so re-lock on the DVL.
    if (++dvl_rejects_ < config_.dvl_max_rejects) return false;
  }
  dvl_rejects_ = 0;
  const Eigen::Matrix<double, 9, 3> pht = p_.block<9, 3>(0, 3);
  const Eigen::Matrix<double, 9, 3> gain = llt.solve(pht.transpose()).transpose();
  x_ += gain * innovation;
  p_ -= gain * pht.transpose();
  p_ = 0.5 * (p_ + p_.transpose()).eval();
  return true;
}

bool OdomFilter::updateZ(double z, double variance) {
  if (!std::isfinite(z) || !(variance > 0.0)) return false;
  const double s = p_(2, 2) + variance;
  const State pht = p_.col(2);
  const State gain = pht / s;
  x_ += gain * (z - x_(2));
  p_ -= gain * pht.transpose();
  p_ = 0.5 * (p_ + p_.transpose()).eval();
  return true;
}

}  // namespace endurance_nav
