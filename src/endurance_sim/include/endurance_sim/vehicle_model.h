#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace endurance_sim {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct Thruster {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // [m] base_link
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit vector, base_link
};

// Vehicle parameters of config/vehicle.yaml. base_link is FLU with its origin at the centre of
// the hull cylinder.
struct VehicleModel {
  double hull_radius = 0.9;                                          // [m]
  double hull_height = 1.6;                                          // [m]
  double mass = 1300.0;                                              // [kg]
  double net_buoyancy = 25.0;                                        // [N] buoyancy - weight, +z up
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d(0, 0, 0.25);  // [m] base_link
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();       // [m] base_link
  Eigen::Vector3d inertia = Eigen::Vector3d(420, 420, 530);  // [kg m^2] principal, about the CG
  Vector6d added_mass = Vector6d::Zero();  // [kg], [kg m^2] surge, sway, heave, roll, pitch, yaw
  Vector6d quadratic_drag = Vector6d::Zero();  // [N s^2/m^2], [N m s^2/rad^2]
  Vector6d linear_drag = Vector6d::Zero();     // [N s/m], [N m s/rad]
  double max_thrust = 150.0;                   // [N] per thruster, both directions
  double thruster_time_constant = 0.15;        // [s] first-order response
  std::vector<Thruster> thrusters;

  // Loads and validates vehicle.yaml; throws ConfigError naming the file, field and range.
  static VehicleModel load(const std::string& path);

  // 6 x N map from thrusts [N] to the body wrench (force [N]; torque [N m] about base_link).
  Eigen::Matrix<double, 6, Eigen::Dynamic> allocationMatrix() const;
  // Rigid-body plus added mass, diagonal [kg], [kg m^2].
  Vector6d totalMass() const;
};

}  // namespace endurance_sim
