#pragma once
// Thrust allocation for the ENDURANCE thruster layout: a body wrench (force [N], torque [N m] in
// base_link, FLU) is mapped to per-thruster forces by the weighted pseudo-inverse of the thruster
// configuration matrix B (6 x n, column i = [d_i; r_i x d_i]). When a thruster would saturate, the
// whole command is scaled down so the wrench direction is kept (a vehicle under ice must not trade
// heave for surge silently).
#include <Eigen/Dense>

#include <string>
#include <vector>

namespace endurance_mission {

struct Thruster {
  std::string name;
  Eigen::Vector3d position;   // [m] base_link
  Eigen::Vector3d direction;  // unit vector, base_link
};

class ThrustAllocator {
 public:
  // Throws std::invalid_argument naming the offending thruster when a direction is not a unit
  // vector or max_thrust is not positive.
  ThrustAllocator(const std::vector<Thruster>& thrusters, double max_thrust);

  // Per-thruster thrust [N] for the requested body wrench [Fx Fy Fz Mx My Mz].
  Eigen::VectorXd allocate(const Eigen::Matrix<double, 6, 1>& wrench) const;

  // Body wrench produced by the given thrusts (B * u).
  Eigen::Matrix<double, 6, 1> wrench(const Eigen::VectorXd& thrust) const;

  std::size_t size() const { return thrusters_.size(); }
  double maxThrust() const { return max_thrust_; }
  const Eigen::MatrixXd& configuration() const { return b_; }

 private:
  std::vector<Thruster> thrusters_;
  double max_thrust_;
  Eigen::MatrixXd b_;       // 6 x n configuration matrix
  Eigen::MatrixXd b_pinv_;  // n x 6 pseudo-inverse
};

}  // namespace endurance_mission
