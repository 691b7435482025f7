#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "endurance_sim/vehicle_model.h"

namespace endurance_sim {

struct VehicleState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // [m] base_link in map
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // base_link -> map
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();        // [m/s] base_link
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // [rad/s] base_link

  bool isFinite() const;
};

// First-order thruster response: each thrust follows its (saturated) command with the time
// constant of vehicle.yaml, discretised exactly so any dt is stable.
class ThrusterBank {
 public:
  explicit ThrusterBank(const VehicleModel& model);
  void step(const std::vector<double>& command, double dt);      // command [N]; size = thrusters
  const std::vector<double>& thrust() const { return thrust_; }  // [N] actual
  Vector6d wrench() const;  // body force [N] and torque [N m] about base_link
  void reset();

 private:
  double max_thrust_;
  double time_constant_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> allocation_;
  std::vector<double> thrust_;
};

// 6-DOF rigid body with added mass, Coriolis/centripetal terms of rigid body and added mass,
// linear + quadratic drag, buoyancy and the restoring moment of a centre of buoyancy above the
// centre of gravity (Fossen, Handbook of Marine Craft Hydrodynamics, 2011, ch. 6-7).
// Integration is semi-implicit Euler: velocities first, with the damping implicit per axis (so
// the large quadratic drag never destabilises even at a coarse dt), then the pose from the new
// velocities, the attitude by the exact quaternion exponential.
class VehicleDynamics {
 public:
  VehicleDynamics(const VehicleModel& model, double gravity);

  // Advances `state` by dt [s] under a body wrench (thrusters + contacts; force [N], torque [N m]
  // about base_link).
  void step(VehicleState& state, const Vector6d& external_wrench, double dt) const;

  // Restoring (gravity + buoyancy) wrench in base_link for a state; buoyancy is scaled by the
  // submerged fraction of the hull so that the vehicle floats at the water line in the melt hole.
  Vector6d restoringWrench(const VehicleState& state) const;
  // Hydrodynamic damping wrench (drag), body frame, for body velocities nu.
  Vector6d dampingWrench(const Vector6d& nu) const;
  // Coriolis and centripetal wrench -C(nu) nu of rigid body plus added mass.
  Vector6d coriolisWrench(const Vector6d& nu) const;

  const VehicleModel& model() const { return model_; }

 private:
  VehicleModel model_;
  double gravity_;
  Vector6d mass_;  // rigid body + added mass, diagonal
};

}  // namespace endurance_sim
