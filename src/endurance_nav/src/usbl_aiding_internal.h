// Helpers shared by the USBL aiding's sources (usbl_aiding.cpp: fixes held and decided;
// usbl_geometry.cpp: fix geometry and masks; usbl_model.cpp: the EKF model). Not installed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <limits>

namespace endurance_nav {
namespace usbl_detail {

/// v^T s^-1 v; infinity when s is not positive definite.
inline double mahalanobis2(const Eigen::Vector2d& v, const Eigen::Matrix2d& s) {
  const double det = s.determinant();
  if (!(det > 0.0)) return std::numeric_limits<double>::infinity();
  return v.dot(s.inverse() * v);
}

/// Eigen-decomposition of a symmetric 2x2 matrix (eigenvalues ascending), closed form.
inline Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> symmetricEigen(const Eigen::Matrix2d& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
  eig.computeDirect(0.5 * (m + m.transpose()));
  return eig;
}

}  // namespace usbl_detail
}  // namespace endurance_nav
