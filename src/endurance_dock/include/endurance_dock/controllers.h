#pragma once

#include <Eigen/Core>
#include <string>

namespace endurance_dock {

/// Direction of the light in base_link from its image angles. The upward camera's optical z is
/// base_link +z; with mount_yaw = 0 the top of the image (-v) points along base_link +x, so
/// +u (theta_x > 0) is base_link +y (left) and +v (theta_y > 0) is base_link -x (aft).
/// Returns the horizontal error (x forward, y left) in radians of view angle.
Eigen::Vector2d angleErrorInBase(double theta_x, double theta_y, double mount_yaw);

struct LateralParams {
  double kp = 3.0;          // [m/s per rad]
  double kd = 0.3;          // [m/s per rad/s]
  double max_speed = 0.25;  // [m/s] per axis
  double mount_yaw = 0.0;   // [rad] yaw of the image top (-v) from base_link +x, CCW
  double max_dt = 1.0;      // [s] a longer gap restarts the derivative

  std::string validate() const;
};

/// PD on the light's view angles -> base_link surge/sway that brings the light overhead.
class LateralPd {
 public:
  explicit LateralPd(const LateralParams& params = LateralParams());
  /// Returns (surge, sway) [m/s] in base_link.
  Eigen::Vector2d update(double theta_x, double theta_y, double stamp);
  void reset() { have_prev_ = false; }
  const LateralParams& params() const { return params_; }

 private:
  LateralParams params_;
  bool have_prev_ = false;
  Eigen::Vector2d prev_error_ = Eigen::Vector2d::Zero();
  double prev_stamp_ = 0.0;
};

struct VerticalParams {
  double kp = 0.3;              // [m/s per m]
  double ki = 0.02;             // [m/s per m s]
  double kd = 0.05;             // [m/s per m/s]
  double max_speed = 0.15;      // [m/s]
  double integral_limit = 2.0;  // [m s] anti-windup bound of the integral term
  /// Vertical control is commanded only while the light is within this angle of the optical
  /// axis (the seed's "PID vertical only when centred"). [rad]
  double centre_gate = 0.012;
  double max_dt = 1.0;  // [s]

  std::string validate() const;
};

/// PID on depth -> heave [m/s, world up]. Output is zero and the integral frozen while the light
/// is off centre; the caller then holds depth.
class VerticalPid {
 public:
  explicit VerticalPid(const VerticalParams& params = VerticalParams());
  /// depth, target_depth: [m] positive down. Returns heave [m/s], positive up.
  double update(double depth, double target_depth, bool centred, double stamp);
  void reset();
  static bool isCentred(double theta_x, double theta_y, double gate);
  const VerticalParams& params() const { return params_; }

 private:
  VerticalParams params_;
  bool have_prev_ = false;
  double prev_error_ = 0.0;
  double prev_stamp_ = 0.0;
  double integral_ = 0.0;
};

}  // namespace endurance_dock
