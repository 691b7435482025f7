#include "endurance_sim/vehicle_dynamics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace endurance_sim {

bool VehicleState::isFinite() const {
  return position.allFinite() && orientation.coeffs().allFinite() && linear_velocity.allFinite() &&
         angular_velocity.allFinite();
}

ThrusterBank::ThrusterBank(const VehicleModel& model)
    : max_thrust_(model.max_thrust),
      time_constant_(model.thruster_time_constant),
      allocation_(model.allocationMatrix()),
      thrust_(model.thrusters.size(), 0.0) {}

void ThrusterBank::step(const std::vector<double>& command, double dt) {
  if (command.size() != thrust_.size()) {
    throw std::invalid_argument("ThrusterBank::step: expected " + std::to_string(thrust_.size()) +
                                " thrust commands, got " + std::to_string(command.size()));
  }
  const double alpha = time_constant_ > 0.0 ? 1.0 - std::exp(-dt / time_constant_) : 1.0;
  for (std::size_t i = 0; i < thrust_.size(); ++i) {
    const double c =
        std::isfinite(command[i]) ? std::min(std::max(command[i], -max_thrust_), max_thrust_) : 0.0;
    thrust_[i] += alpha * (c - thrust_[i]);
  }
}

Vector6d ThrusterBank::wrench() const {
  Eigen::VectorXd t(static_cast<int>(thrust_.size()));
  for (std::size_t i = 0; i < thrust_.size(); ++i) {
    t[static_cast<int>(i)] = thrust_[i];
  }
  return allocation_ * t;
}

void ThrusterBank::reset() { std::fill(thrust_.begin(), thrust_.end(), 0.0); }

VehicleDynamics::VehicleDynamics(const VehicleModel& model, double gravity)
    : model_(model), gravity_(gravity), mass_(model.totalMass()) {}

Vector6d VehicleDynamics::restoringWrench(const VehicleState& state) const {
  const double weight = model_.mass * gravity_;  // [N]
  // Submerged fraction of the hull height below the water line z = 0 (tilt neglected: the
  // vehicle is only ever near the surface inside the vertical melt hole).
  const double bottom = state.position.z() - 0.5 * model_.hull_height;
  const double fraction = std::min(std::max(-bottom / model_.hull_height, 0.0), 1.0);
  const double buoyancy = (weight + model_.net_buoyancy) * fraction;
  const Eigen::Matrix3d r_t = state.orientation.toRotationMatrix().transpose();
  const Eigen::Vector3d up = r_t * Eigen::Vector3d::UnitZ();  // map +z in body
  const Eigen::Vector3d f_gravity = -weight * up;
  const Eigen::Vector3d f_buoyancy = buoyancy * up;
  Vector6d w;
  w.head<3>() = f_gravity + f_buoyancy;
  w.tail<3>() =
      model_.centre_of_gravity.cross(f_gravity) + model_.centre_of_buoyancy.cross(f_buoyancy);
  return w;
}

Vector6d VehicleDynamics::dampingWrench(const Vector6d& nu) const {
  return -(model_.linear_drag.cwiseProduct(nu) +
           model_.quadratic_drag.cwiseProduct(nu.cwiseProduct(nu.cwiseAbs())));
}

Vector6d VehicleDynamics::coriolisWrench(const Vector6d& nu) const {
  const Eigen::Vector3d v = nu.head<3>();
  const Eigen::Vector3d w = nu.tail<3>();
  // Momenta of rigid body + added mass (diagonal mass matrix, CG at the base_link origin).
  const Eigen::Vector3d p_lin = mass_.head<3>().cwiseProduct(v);
  const Eigen::Vector3d p_ang = mass_.tail<3>().cwiseProduct(w);
  // Added-mass Munk moment: v x (M_A v); the rigid-body part of v x (m v) is zero.
  const Eigen::Vector3d p_lin_added = model_.added_mass.head<3>().cwiseProduct(v);
  Vector6d c;
  c.head<3>() = -w.cross(p_lin);
  c.tail<3>() = -w.cross(p_ang) - v.cross(p_lin_added);
  return c;
}

void VehicleDynamics::step(VehicleState& state, const Vector6d& external_wrench, double dt) const {
  Vector6d nu;
  nu << state.linear_velocity, state.angular_velocity;
  const Vector6d tau = external_wrench + restoringWrench(state) + coriolisWrench(nu);
  // Implicit damping per axis: M (nu' - nu) / dt = tau - (c + k |nu|) nu'.
  const Vector6d damping = model_.linear_drag + model_.quadratic_drag.cwiseProduct(nu.cwiseAbs());
  const Vector6d momentum = mass_.cwiseProduct(nu) + dt * tau;
  const Vector6d nu_new = momentum.cwiseQuotient(mass_ + dt * damping);
  state.linear_velocity = nu_new.head<3>();
  state.angular_velocity = nu_new.tail<3>();

  state.position += state.orientation * (state.linear_velocity * dt);
  const Eigen::Vector3d dtheta = state.angular_velocity * dt;  // [rad] body
  const double angle = dtheta.norm();
  if (angle > 1e-12) {
    state.orientation =
        state.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle));
  }
  state.orientation.normalize();
}

}  // namespace endurance_sim
