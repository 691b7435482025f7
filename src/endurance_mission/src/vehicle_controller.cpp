#include "endurance_mission/vehicle_controller.h"

#include <algorithm>
#include <cmath>

namespace endurance_mission {

double wrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  return a - M_PI;
}

double Pid::update(double error, double error_rate, double dt) {
  if (dt > 0.0 && g_.ki > 0.0) {
    integral_ += g_.ki * error * dt;
    integral_ = std::clamp(integral_, -g_.i_limit, g_.i_limit);
  }
  return g_.kp * error + integral_ + g_.kd * error_rate;
}

VehicleController::VehicleController(const ControllerConfig& config,
                                     const ThrustAllocator& allocator)
    : c_(config),
      alloc_(allocator),
      surge_(config.surge),
      sway_(config.sway),
      heave_(config.heave),
      depth_(config.depth),
      yaw_rate_(config.yaw_rate),
      heading_(config.heading) {}

void VehicleController::reset() {
  for (Pid* p : {&surge_, &sway_, &heave_, &depth_, &yaw_rate_, &heading_}) p->reset();
}

Eigen::VectorXd VehicleController::update(const Setpoint& sp, const VehicleState& s, double dt) {
  const Eigen::Matrix3d r = s.orientation.toRotationMatrix();  // body -> map
  const Eigen::Vector3d v_world = r * s.linear_velocity;
  const Eigen::Vector3d w_world = r * s.angular_velocity;
  const double yaw = std::atan2(r(1, 0), r(0, 0));

  // Horizontal velocity setpoints are in the body frame; control them in a yaw-only frame so the
  // vehicle's pitch does not leak heave into surge.
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double v_fwd = cy * v_world.x() + sy * v_world.y();
  const double v_left = -sy * v_world.x() + cy * v_world.y();
  const double surge_sp = std::clamp(sp.surge, -c_.max_speed, c_.max_speed);
  const double sway_sp = std::clamp(sp.sway, -c_.max_speed, c_.max_speed);
  const double f_fwd = surge_.update(surge_sp - v_fwd, 0.0, dt) +
                       c_.quadratic_drag[0] * surge_sp * std::abs(surge_sp) +
                       c_.linear_drag[0] * surge_sp;
  const double f_left = sway_.update(sway_sp - v_left, 0.0, dt) +
                        c_.quadratic_drag[1] * sway_sp * std::abs(sway_sp) +
                        c_.linear_drag[1] * sway_sp;

  // Vertical: depth hold cascades into a heave-rate loop; idle leaves buoyancy to act.
  double f_up = 0.0;
  if (sp.depth_mode != Setpoint::DepthMode::kIdle) {
    double heave_sp = sp.heave;
    if (sp.depth_mode == Setpoint::DepthMode::kHold) {
      const double depth = -s.position.z();
      // depth error > 0: too shallow -> heave down (negative up-rate)
      heave_sp = -depth_.update(sp.depth - depth, 0.0, dt);
    }
    heave_sp = std::clamp(heave_sp, -c_.max_heave, c_.max_heave);
    f_up = heave_.update(heave_sp - v_world.z(), 0.0, dt) - c_.net_buoyancy +
           c_.quadratic_drag[2] * heave_sp * std::abs(heave_sp) + c_.linear_drag[2] * heave_sp;
  }

  double yaw_rate_sp = sp.yaw_rate;
  if (sp.heading_mode == Setpoint::HeadingMode::kHold)
    yaw_rate_sp = heading_.update(wrapAngle(sp.heading - yaw), 0.0, dt);
  yaw_rate_sp = std::clamp(yaw_rate_sp, -c_.max_yaw_rate, c_.max_yaw_rate);
  const double m_z = yaw_rate_.update(yaw_rate_sp - w_world.z(), 0.0, dt) +
                     c_.quadratic_drag[5] * yaw_rate_sp * std::abs(yaw_rate_sp) +
                     c_.linear_drag[5] * yaw_rate_sp;

  // World-frame wrench (horizontal force from the yaw frame), rotated into the body.
  const Eigen::Vector3d f_world(cy * f_fwd - sy * f_left, sy * f_fwd + cy * f_left, f_up);
  const Eigen::Vector3d m_world(0.0, 0.0, m_z);
  Eigen::Vector3d f_body = r.transpose() * f_world;
  Eigen::Vector3d m_body = r.transpose() * m_world;
  // Levelling: drive roll and pitch to zero (the hull's righting moment does most of the work).
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  m_body.x() += -c_.level.kp * roll - c_.level.kd * s.angular_velocity.x();
  m_body.y() += -c_.level.kp * pitch - c_.level.kd * s.angular_velocity.y();

  wrench_ << f_body, m_body;
  return alloc_.allocate(wrench_);
}

}  // namespace endurance_mission
