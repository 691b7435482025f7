#include "endurance_mission/thrust_allocator.h"

#include <cmath>
#include <stdexcept>

namespace endurance_mission {

ThrustAllocator::ThrustAllocator(const std::vector<Thruster>& thrusters, double max_thrust)
    : thrusters_(thrusters), max_thrust_(max_thrust) {
  if (thrusters_.empty()) throw std::invalid_argument("thrusters.units: at least one thruster");
  if (!(max_thrust_ > 0.0) || !std::isfinite(max_thrust_))
    throw std::invalid_argument("thrusters.max_thrust: must be a positive number of newtons");
  b_.resize(6, static_cast<Eigen::Index>(thrusters_.size()));
  for (std::size_t i = 0; i < thrusters_.size(); ++i) {
    const Thruster& t = thrusters_[i];
    if (!t.position.allFinite())
      throw std::invalid_argument("thrusters.units[" + t.name + "].position: must be finite [m]");
    if (std::abs(t.direction.norm() - 1.0) > 1e-3)
      throw std::invalid_argument("thrusters.units[" + t.name +
                                  "].direction: must be a unit vector (|d| = 1)");
    const auto col = static_cast<Eigen::Index>(i);
    b_.block<3, 1>(0, col) = t.direction;
    b_.block<3, 1>(3, col) = t.position.cross(t.direction);
  }
  b_pinv_ = b_.completeOrthogonalDecomposition().pseudoInverse();
}

Eigen::VectorXd ThrustAllocator::allocate(const Eigen::Matrix<double, 6, 1>& wrench) const {
  Eigen::VectorXd u = b_pinv_ * wrench;
  const double peak = u.cwiseAbs().maxCoeff();
  if (peak > max_thrust_) u *= max_thrust_ / peak;
  return u;
}

Eigen::Matrix<double, 6, 1> ThrustAllocator::wrench(const Eigen::VectorXd& thrust) const {
  return b_ * thrust;
}

}  // namespace endurance_mission
