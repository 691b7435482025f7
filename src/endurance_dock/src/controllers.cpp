#include "endurance_dock/controllers.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace endurance_dock {

Eigen::Vector2d angleErrorInBase(double theta_x, double theta_y, double mount_yaw) {
  const Eigen::Vector2d image_up(-theta_y, theta_x);  // (forward, left) for mount_yaw = 0
  const double c = std::cos(mount_yaw);
  const double s = std::sin(mount_yaw);
  return Eigen::Vector2d(c * image_up.x() - s * image_up.y(), s * image_up.x() + c * image_up.y());
}

std::string LateralParams::validate() const {
  std::ostringstream os;
  if (!(kp >= 0.0) || !(kp <= 100.0)) {
    os << "lateral kp = " << kp << " is outside [0, 100]";
  } else if (!(kd >= 0.0) || !(kd <= 100.0)) {
    os << "lateral kd = " << kd << " is outside [0, 100]";
  } else if (!(max_speed > 0.0) || !(max_speed <= 5.0)) {
    os << "lateral max_speed = " << max_speed << " m/s is outside (0, 5]";
  } else if (!std::isfinite(mount_yaw) || std::fabs(mount_yaw) > 2.0 * M_PI) {
    os << "mount_yaw = " << mount_yaw << " rad is outside [-2 pi, 2 pi]";
  } else if (!(max_dt > 0.0) || !(max_dt <= 10.0)) {
    os << "lateral max_dt = " << max_dt << " s is outside (0, 10]";
  }
  return os.str();
}

LateralPd::LateralPd(const LateralParams& params) : params_(params) {
  const std::string error = params.validate();
  if (!error.empty()) {
    throw std::invalid_argument(error);
  }
}

Eigen::Vector2d LateralPd::update(double theta_x, double theta_y, double stamp) {
  const Eigen::Vector2d e = angleErrorInBase(theta_x, theta_y, params_.mount_yaw);
  Eigen::Vector2d de = Eigen::Vector2d::Zero();
  const double dt = stamp - prev_stamp_;
  if (have_prev_ && dt > 1e-6 && dt <= params_.max_dt) {
    de = (e - prev_error_) / dt;
  }
  have_prev_ = true;
  prev_error_ = e;
  prev_stamp_ = stamp;
  Eigen::Vector2d cmd = params_.kp * e + params_.kd * de;
  cmd.x() = std::clamp(cmd.x(), -params_.max_speed, params_.max_speed);
  cmd.y() = std::clamp(cmd.y(), -params_.max_speed, params_.max_speed);
  return cmd;
}

std::string VerticalParams::validate() const {
  std::ostringstream os;
  if (!(kp >= 0.0) || !(kp <= 100.0)) {
    os << "vertical kp = " << kp << " is outside [0, 100]";
  } else if (!(ki >= 0.0) || !(ki <= 100.0)) {
    os << "vertical ki = " << ki << " is outside [0, 100]";
  } else if (!(kd >= 0.0) || !(kd <= 100.0)) {
    os << "vertical kd = " << kd << " is outside [0, 100]";
  } else if (!(max_speed > 0.0) || !(max_speed <= 5.0)) {
    os << "vertical max_speed = " << max_speed << " m/s is outside (0, 5]";
  } else if (!(integral_limit >= 0.0) || !(integral_limit <= 100.0)) {
    os << "integral_limit = " << integral_limit << " m s is outside [0, 100]";
  } else if (!(centre_gate > 0.0) || !(centre_gate <= 1.0)) {
    os << "centre_gate = " << centre_gate << " rad is outside (0, 1]";
  } else if (!(max_dt > 0.0) || !(max_dt <= 10.0)) {
    os << "vertical max_dt = " << max_dt << " s is outside (0, 10]";
  }
  return os.str();
}

VerticalPid::VerticalPid(const VerticalParams& params) : params_(params) {
  const std::string error = params.validate();
  if (!error.empty()) {
    throw std::invalid_argument(error);
  }
}

void VerticalPid::reset() {
  have_prev_ = false;
  integral_ = 0.0;
}

bool VerticalPid::isCentred(double theta_x, double theta_y, double gate) {
  return theta_x * theta_x + theta_y * theta_y <= gate * gate;
}

double VerticalPid::update(double depth, double target_depth, bool centred, double stamp) {
  const double e = depth - target_depth;  // [m] > 0: too deep, go up
  const double dt = stamp - prev_stamp_;
  const bool dt_ok = have_prev_ && dt > 1e-6 && dt <= params_.max_dt;
  if (!centred) {
    // Hold: forget the derivative, keep (freeze) the integral.
    have_prev_ = false;
    return 0.0;
  }
  double de = 0.0;
  if (dt_ok) {
    integral_ = std::clamp(integral_ + e * dt, -params_.integral_limit, params_.integral_limit);
    de = (e - prev_error_) / dt;
  }
  have_prev_ = true;
  prev_error_ = e;
  prev_stamp_ = stamp;
  const double heave = params_.kp * e + params_.ki * integral_ + params_.kd * de;
  return std::clamp(heave, -params_.max_speed, params_.max_speed);
}

}  // namespace endurance_dock
