#include "endurance_nav/synthetic_mission.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace endurance_nav {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

bool insidePolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
        p.x() < (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) +
                    poly[i].x()) {
      inside = !inside;
    }
  }
  return inside;
}

Eigen::Quaterniond attitudeOf(double yaw, double pitch, double roll) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

}  // namespace

SyntheticMission::SyntheticMission(const SyntheticConfig& config)
    : config_(config), rng_(config.seed) {
  if (config_.waypoints.size() < 2) {
    throw std::invalid_argument("synthetic mission: waypoints needs at least 2 points");
  }
  if (!(config_.imu_rate >= 1.0 && config_.imu_rate <= 2000.0)) {
    throw std::invalid_argument("synthetic mission: imu_rate must be in [1, 2000] Hz");
  }
  if (!(config_.dvl_rate > 0.0 && config_.pressure_rate > 0.0)) {
    throw std::invalid_argument("synthetic mission: dvl_rate and pressure_rate must be > 0");
  }
  if (config_.noise_free) {
    SensorErrorModel zero;
    zero.dvl_scale_sigma = zero.dvl_noise = zero.heading_bias_sigma = zero.heading_walk = 0.0;
    zero.heading_noise = zero.tilt_noise = zero.accel_bias_sigma = zero.accel_noise = 0.0;
    zero.gyro_noise = zero.depth_noise = zero.usbl_sigma_constant = 0.0;
    zero.usbl_sigma_per_range = zero.usbl_vertical_noise = 0.0;
    zero.usbl_latency = config_.errors.usbl_latency;
    config_.errors = zero;
  }
  const auto& e = config_.errors;
  dvl_scale_ = gauss(e.dvl_scale_sigma);
  heading_bias_ = gauss(e.heading_bias_sigma);
  accel_bias_ = Eigen::Vector3d(gauss(e.accel_bias_sigma), gauss(e.accel_bias_sigma),
                                gauss(e.accel_bias_sigma));
  for (std::size_t i = 0; i < config_.multipath.offset_zones.size(); ++i) {
    const double m =
        config_.multipath.zone_offset_min +
        uniform_(rng_) * (config_.multipath.zone_offset_max - config_.multipath.zone_offset_min);
    const double a = uniform_(rng_) * 2.0 * kPi;
    zone_offsets_.emplace_back(m * std::cos(a), m * std::sin(a));
  }
  truth_.position =
      Eigen::Vector3d(config_.waypoints[0].x(), config_.waypoints[0].y(), -config_.depth);
  const Eigen::Vector2d first = config_.waypoints[1] - config_.waypoints[0];
  yaw_ = std::atan2(first.y(), first.x());
  truth_.attitude = attitudeOf(yaw_, 0.0, 0.0);
  next_usbl_ = config_.usbl_period > 0.0 ? config_.usbl_period : 1e300;
}

double SyntheticMission::gauss(double sigma) { return sigma > 0.0 ? sigma * normal_(rng_) : 0.0; }

bool SyntheticMission::inDropout(double t) const {
  for (const auto& d : config_.dvl_dropouts) {
    if (t >= d.first && t < d.second) return true;
  }
  return false;
}

Eigen::Vector2d SyntheticMission::multipathError(const Eigen::Vector2d& xy, bool* active) {
  *active = false;
  for (const auto& m : config_.multipath.mirrors) {
    const Eigen::Vector2d ab = m.b - m.a;
    const double len = ab.norm();
    if (len <= 0.0) continue;
    const double along = (xy - m.a).dot(ab) / (len * len);
    const Eigen::Vector2d n(-ab.y() / len, ab.x() / len);
    const double s = (xy - m.a).dot(n);
    if (along >= 0.0 && along <= 1.0 && std::abs(s) < config_.multipath.mirror_influence &&
        uniform_(rng_) < config_.multipath.mirror_probability) {
      *active = true;
      return -2.0 * s * n;  // the reflected path places the vehicle at its mirror image
    }
  }
  for (std::size_t i = 0; i < config_.multipath.offset_zones.size(); ++i) {
    if (insidePolygon(xy, config_.multipath.offset_zones[i].vertices) &&
        uniform_(rng_) < config_.multipath.zone_probability) {
      *active = true;
      return zone_offsets_[i];
    }
  }
  return Eigen::Vector2d::Zero();
}

void SyntheticMission::step() {
  const double dt = 1.0 / config_.imu_rate;
  const auto& e = config_.errors;
  const Eigen::Vector3d v_old = truth_.velocity;
  const Eigen::Quaterniond q_old = truth_.attitude;

  // Guidance toward the current waypoint.
  double yaw_rate = 0.0;
  double surge_cmd = 0.0;
  if (target_ < config_.waypoints.size()) {
    const Eigen::Vector2d to = config_.waypoints[target_] - truth_.position.head<2>();
    const double dist = to.norm();
    const bool last = target_ + 1 == config_.waypoints.size();
    const double err = wrapAngle(std::atan2(to.y(), to.x()) - yaw_);
    yaw_rate = std::clamp(0.5 * err, -config_.max_yaw_rate, config_.max_yaw_rate);
    surge_cmd = std::abs(err) > kPi / 2.0 ? 0.05 : config_.speed * std::max(0.1, std::cos(err));
    if (last) surge_cmd = std::min(surge_cmd, 0.1 * dist);
    if (dist < (last ? 0.3 : 3.0)) {
      ++target_;
      if (target_ == config_.waypoints.size()) hover_since_ = truth_.stamp;
    }
  }
  surge_ += std::clamp(surge_cmd - surge_, -0.05 * dt, 0.05 * dt);
  yaw_ += yaw_rate * dt;
  const double t = truth_.stamp + dt;
  const double w_z = 2.0 * kPi / 120.0;
  const double z = -config_.depth + config_.depth_oscillation * std::sin(w_z * t);
  const double vz = config_.depth_oscillation * w_z * std::cos(w_z * t);
  const Eigen::Vector3d v_new(surge_ * std::cos(yaw_), surge_ * std::sin(yaw_), vz);
  truth_.position.head<2>() += 0.5 * (v_old + v_new).head<2>() * dt;
  truth_.position.z() = z;
  truth_.distance += v_new.head<2>().norm() * dt;
  truth_.velocity = v_new;
  truth_.stamp = t;
  const double pitch = 2.0 * kDeg * std::sin(2.0 * kPi * t / 40.0);
  const double roll = 1.0 * kDeg * std::sin(2.0 * kPi * t / 25.0);
  truth_.attitude = attitudeOf(yaw_, pitch, roll);
  const Eigen::AngleAxisd delta(q_old.conjugate() * truth_.attitude);
  const Eigen::Vector3d omega = delta.axis() * delta.angle() / dt;  // [rad/s] body
  const Eigen::Vector3d accel = (v_new - v_old) / dt;

  if (hover_since_ >= 0.0 && t - hover_since_ > config_.end_hover) finished_ = true;
  if (t > config_.max_duration) finished_ = true;

  // AHRS.
  heading_bias_ += e.heading_walk * std::sqrt(dt) * normal_(rng_);
  SyntheticEvent imu;
  imu.type = SyntheticEvent::Type::kImu;
  imu.delivery = t;
  imu.imu.stamp = t;
  imu.imu.orientation =
      Eigen::AngleAxisd(heading_bias_ + gauss(e.heading_noise), Eigen::Vector3d::UnitZ()) *
      truth_.attitude * Eigen::AngleAxisd(gauss(e.tilt_noise), Eigen::Vector3d::UnitX()) *
      Eigen::AngleAxisd(gauss(e.tilt_noise), Eigen::Vector3d::UnitY());
  imu.imu.angular_velocity =
      omega + Eigen::Vector3d(gauss(e.gyro_noise), gauss(e.gyro_noise), gauss(e.gyro_noise));
  imu.imu.linear_acceleration =
      truth_.attitude.conjugate() * (accel + Eigen::Vector3d(0.0, 0.0, 9.80665)) + accel_bias_ +
      Eigen::Vector3d(gauss(e.accel_noise), gauss(e.accel_noise), gauss(e.accel_noise));
  queue_.push(imu);

  if (t >= next_dvl_) {
    next_dvl_ = t + 1.0 / config_.dvl_rate;
    SyntheticEvent dvl;
    dvl.type = SyntheticEvent::Type::kDvl;
    dvl.delivery = t + 0.005;
    dvl.dvl.stamp = t;
    const Eigen::Vector3d v_body =
        truth_.attitude.conjugate() * v_new + omega.cross(config_.dvl.lever_arm);
    const Eigen::Vector3d v_inst = config_.dvl.mounting.conjugate() * v_body;
    dvl.dvl.velocity = (1.0 + dvl_scale_) * v_inst +
                       Eigen::Vector3d(gauss(e.dvl_noise), gauss(e.dvl_noise), gauss(e.dvl_noise));
    const bool lock = !inDropout(t);
    dvl.dvl.velocity_valid = lock;
    dvl.dvl.beam_valid = {{lock, lock, lock, lock}};
    dvl.dvl.altitude = lock ? 20.0 : -1.0;
    queue_.push(dvl);
  }
  if (t >= next_pressure_) {
    next_pressure_ = t + 0.5 / config_.pressure_rate;
    SyntheticEvent pr;
    pr.type = SyntheticEvent::Type::kPressure;
    pr.delivery = t;
    pr.pressure.stamp = t;
    pr.pressure.sensor = pressure_toggle_;
    const Eigen::Vector3d arm =
        truth_.attitude *
        config_.depth_sensors.lever_arm[static_cast<std::size_t>(pressure_toggle_)];
    const double depth = -(truth_.position.z() + arm.z()) + gauss(e.depth_noise);
    pr.pressure.pressure = config_.water.pressureAtDepth(depth);
    pressure_toggle_ = 1 - pressure_toggle_;
    queue_.push(pr);
  }
  if (t >= next_usbl_) {
    next_usbl_ = t + config_.usbl_period;
    SyntheticEvent fix;
    fix.type = SyntheticEvent::Type::kUsbl;
    fix.usbl.stamp = t;
    fix.delivery = t + std::max(0.05, e.usbl_latency +
                                          (config_.noise_free ? 0.0 : 2.0 * uniform_(rng_) - 1.0));
    const Eigen::Vector3d p_u = truth_.position + truth_.attitude * config_.usbl.lever_arm;
    const Eigen::Vector3d d_true = config_.usbl.transponder_position - p_u;
    const double sigma = e.usbl_sigma_constant + e.usbl_sigma_per_range * d_true.norm();
    bool active = false;
    const Eigen::Vector2d mp = multipathError(truth_.position.head<2>(), &active);
    fix.multipath = active;
    const Eigen::Vector2d apparent =
        p_u.head<2>() + mp + Eigen::Vector2d(gauss(sigma), gauss(sigma));
    Eigen::Vector3d d_meas;
    d_meas.head<2>() = config_.usbl.transponder_position.head<2>() - apparent;
    d_meas.z() = d_true.z() + gauss(e.usbl_vertical_noise);
    fix.usbl.range = std::sqrt(d_meas.head<2>().squaredNorm() + d_true.z() * d_true.z());
    fix.usbl.relative_position =
        config_.usbl.mounting.conjugate() * (truth_.attitude.conjugate() * d_meas);
    queue_.push(fix);
  }
}

bool SyntheticMission::next(SyntheticEvent* event) {
  while (!finished_ && (queue_.empty() || queue_.top().delivery > truth_.stamp)) step();
  if (queue_.empty()) return false;
  if (finished_ && queue_.top().delivery > truth_.stamp + 10.0) return false;
  *event = queue_.top();
  queue_.pop();
  return true;
}

}  // namespace endurance_nav
