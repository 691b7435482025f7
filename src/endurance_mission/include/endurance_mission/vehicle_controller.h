#pragma once
// Low-level vehicle controller: velocity setpoints (surge, sway in base_link; heave or depth hold;
// yaw rate or heading hold) -> body wrench -> thrust allocation. PID per axis plus feed-forward of
// the vehicle's net buoyancy and quadratic drag, and a pitch/roll levelling term. ROS-free.
#include <Eigen/Dense>

#include "endurance_mission/thrust_allocator.h"

namespace endurance_mission {

struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double i_limit = 0.0;  // anti-windup clamp on the integral term's contribution [N] or [N m]
};

class Pid {
 public:
  Pid() = default;
  explicit Pid(const PidGains& g) : g_(g) {}
  // error, its derivative (measured, so setpoint steps do not kick), time step [s]
  double update(double error, double error_rate, double dt);
  void reset() { integral_ = 0.0; }

 private:
  PidGains g_;
  double integral_ = 0.0;
};

struct ControllerConfig {
  PidGains surge{900.0, 60.0, 0.0, 60.0};     // [N per m/s]
  PidGains sway{900.0, 60.0, 0.0, 60.0};      // [N per m/s]
  PidGains heave{1200.0, 80.0, 0.0, 80.0};    // [N per m/s]
  PidGains depth{0.6, 0.02, 0.0, 0.2};        // depth error [m] -> heave rate [m/s]
  PidGains yaw_rate{600.0, 40.0, 0.0, 40.0};  // [N m per rad/s]
  PidGains heading{0.5, 0.0, 0.0, 0.0};       // heading error [rad] -> yaw rate [rad/s]
  PidGains level{300.0, 0.0, 250.0, 0.0};     // roll/pitch [rad] -> torque [N m]
  double max_speed = 0.6;                     // [m/s] horizontal setpoint clamp
  double max_heave = 0.4;                     // [m/s]
  double max_yaw_rate = 0.3;                  // [rad/s]
  double net_buoyancy = 25.0;                 // [N], +z up: feed-forward
  Eigen::Matrix<double, 6, 1> quadratic_drag = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> linear_drag = Eigen::Matrix<double, 6, 1>::Zero();
};

struct Setpoint {
  enum class DepthMode { kVelocity, kHold, kIdle };
  enum class HeadingMode { kRate, kHold };
  double surge = 0.0, sway = 0.0, heave = 0.0, yaw_rate = 0.0;  // [m/s], [rad/s]
  DepthMode depth_mode = DepthMode::kIdle;
  double depth = 0.0;  // [m] positive down
  HeadingMode heading_mode = HeadingMode::kRate;
  double heading = 0.0;  // [rad] ENU yaw
};

struct VehicleState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // [m] map (ENU)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // base_link in map
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();        // [m/s] base_link
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // [rad/s] base_link
};

class VehicleController {
 public:
  VehicleController(const ControllerConfig& config, const ThrustAllocator& allocator);
  // One control step; returns per-thruster thrust [N].
  Eigen::VectorXd update(const Setpoint& sp, const VehicleState& state, double dt);
  // Body wrench of the last update, before allocation.
  const Eigen::Matrix<double, 6, 1>& lastWrench() const { return wrench_; }
  void reset();

 private:
  ControllerConfig c_;
  ThrustAllocator alloc_;
  Pid surge_, sway_, heave_, depth_, yaw_rate_, heading_;
  Eigen::Matrix<double, 6, 1> wrench_ = Eigen::Matrix<double, 6, 1>::Zero();
};

// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

}  // namespace endurance_mission
