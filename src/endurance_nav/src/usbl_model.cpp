// USBL aiding, section 2 of docs/usbl_aiding.md: the offset and the fix models with their
// Jacobians, the covariance between two times, and the (extended) Kalman update.
#include "endurance_nav/usbl_aiding.h"

#include "usbl_aiding_internal.h"

#include <algorithm>
#include <cmath>

namespace endurance_nav {

using usbl_detail::symmetricEigen;

Eigen::Matrix2d clampPsd(const Eigen::Matrix2d& m) {
  const auto eig = symmetricEigen(m);
  const Eigen::Vector2d ev = eig.eigenvalues().cwiseMax(0.0);
  return eig.eigenvectors() * ev.asDiagonal() * eig.eigenvectors().transpose();
}

Eigen::Matrix2d capCovariance(const Eigen::Matrix2d& covariance, double max_sigma) {
  const auto eig = symmetricEigen(covariance);
  const Eigen::Vector2d ev = eig.eigenvalues().cwiseMax(0.0).cwiseMin(max_sigma * max_sigma);
  return eig.eigenvectors() * ev.asDiagonal() * eig.eigenvectors().transpose();
}

Eigen::Vector2d UsblAiding::offsetAt(const State& x, const Eigen::Vector2d& d) {
  // o = c + (R(-b) / (1 + s) - I) d (section 2), exactly: the heading error is ~2 deg near the
  // magnetic pole, and its second-order term b^2/2 is 0.06 % of every length, a third of the
  // DVL's scale error.
  return x.head<2>() + Eigen::Rotation2Dd(-x(2)) * d / (1.0 + x(3)) - d;
}

UsblAiding::Jacobian UsblAiding::offsetJacobian(const State& x, const Eigen::Vector2d& d) {
  // d/db R(-b) v = -J R(-b) v with J v = (-v_y, v_x); d/ds (1 + s)^-1 = -(1 + s)^-2.
  const Eigen::Vector2d rd = Eigen::Rotation2Dd(-x(2)) * d / (1.0 + x(3));
  Jacobian h;
  h.leftCols<2>().setIdentity();
  h.col(2) = Eigen::Vector2d(rd.y(), -rd.x());
  h.col(3) = -rd / (1.0 + x(3));
  return h;
}

Eigen::Vector2d UsblAiding::predictFix(const State& x, const Eigen::Vector2d& d,
                                       const Eigen::Vector2d& transponder) {
  // The fix's vehicle-to-transponder vector as the state predicts it, R(b) (T - p), rotated by the
  // same heading error as the fix: with A = T - c (T from the track's start), T - p =
  // A - R(-b) d / (1 + s), and z = T - d - R(b) (T - p) = c + (I - R(b)) A + (1 / (1 + s) - 1) d.
  // Evaluated at the prediction, not at the fix's own (noisy) vector: a Jacobian taken at the
  // measurement would carry the fix's noise, metres at long range, as a lever on b.
  const Eigen::Vector2d a = transponder - x.head<2>();
  return x.head<2>() + a - Eigen::Rotation2Dd(x(2)) * a + (1.0 / (1.0 + x(3)) - 1.0) * d;
}

UsblAiding::Jacobian UsblAiding::fixJacobian(const State& x, const Eigen::Vector2d& d,
                                             const Eigen::Vector2d& transponder,
                                             double min_lever) {
  const Eigen::Rotation2Dd rotate(x(2));
  const Eigen::Vector2d a = transponder - x.head<2>();
  const Eigen::Vector2d ra = rotate * a;
  Jacobian h;
  h.leftCols<2>() = rotate.toRotationMatrix();
  // -J R(b) A; zero when the lever A is too short to observe the heading error (section 2): the
  // fix then leaves it and its correlations alone rather than turn the start offset's error into
  // a rotation.
  h.col(2) = a.norm() < min_lever ? Eigen::Vector2d::Zero() : Eigen::Vector2d(ra.y(), -ra.x());
  h.col(3) = -d / ((1.0 + x(3)) * (1.0 + x(3)));
  return h;
}

UsblAiding::Covariance UsblAiding::propagatedCovariance(const Eigen::Matrix2d& odom_cov_at,
                                                        double stamp) const {
  // The DR covariance only grows between two times in the absence of absolute horizontal
  // measurements, so |difference| is the random-walk increment either way in time.
  const Eigen::Matrix2d diff = odom_cov_at - ref_odom_covariance_;
  Covariance p = p_;
  p.topLeftCorner<2, 2>() += clampPsd(diff.trace() >= 0.0 ? diff : Eigen::Matrix2d(-diff));
  const double dt = std::abs(stamp - ref_stamp_);
  p(2, 2) += config_.heading_error_walk * config_.heading_error_walk * dt;
  p(3, 3) += config_.scale_error_walk * config_.scale_error_walk * dt;
  return p;
}

Eigen::Vector2d UsblAiding::offset(const Eigen::Vector2d& odom_xy) const {
  return offsetAt(x_, odom_xy - odom_origin_);
}

Eigen::Matrix2d UsblAiding::covariance(const OdomSnapshot& now) const {
  const Eigen::Vector2d d = now.position.head<2>() - odom_origin_;
  const Jacobian h = offsetJacobian(x_, d);
  const Eigen::Matrix2d c = h * propagatedCovariance(now.covariance_xy, now.stamp) * h.transpose();
  return 0.5 * (c + c.transpose());
}

void UsblAiding::fuse(const Candidate& fix) {
  const Eigen::Matrix2d& r = fix.noise;
  const Eigen::Matrix2d& odom_cov_at = fix.odom_covariance;
  const double stamp = fix.report.stamp;
  // Linearised at the current estimate (extended Kalman filter).
  const Jacobian h =
      fixJacobian(x_, fix.d, fix.transponder_xy, config_.heading_error_min_lever);
  Covariance p;
  Eigen::Matrix2d noise = r;
  if (stamp >= ref_stamp_) {
    p = propagatedCovariance(odom_cov_at, stamp);
    ref_stamp_ = stamp;
    ref_odom_covariance_ = odom_cov_at;
  } else {
    // Out of sequence: c(ref) = c(t_k) + w, so z measures the state at ref with the random-walk
    // increment in between added to its noise.
    p = p_;
    noise += clampPsd(ref_odom_covariance_ - odom_cov_at);
    const double dt = ref_stamp_ - stamp;
    noise +=
        h.col(2) * h.col(2).transpose() * config_.heading_error_walk * config_.heading_error_walk *
            dt +
        h.col(3) * h.col(3).transpose() * config_.scale_error_walk * config_.scale_error_walk * dt;
  }
  const Eigen::Matrix2d s = h * p * h.transpose() + noise;
  const Eigen::Matrix<double, 4, 2> gain = p * h.transpose() * s.inverse();
  x_ += gain * (fix.offset_measurement - predictFix(x_, fix.d, fix.transponder_xy));
  // Joseph form: stays symmetric positive semi-definite over thousands of fixes.
  const Covariance a = Covariance::Identity() - gain * h;
  p_ = a * p * a.transpose() + gain * noise * gain.transpose();
  p_ = 0.5 * (p_ + p_.transpose()).eval();
  last_accepted_stamp_ = std::max(last_accepted_stamp_, stamp);
}

}  // namespace endurance_nav
