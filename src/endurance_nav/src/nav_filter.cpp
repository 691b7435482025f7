#include "endurance_nav/nav_filter.h"

#include <endurance_common/params.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace endurance_nav {

using endurance_common::checkRange;

const char* depthFaultName(DepthFault fault) {
  switch (fault) {
    case DepthFault::kNone:
      return "ok";
    case DepthFault::kRange:
      return "out_of_range";
    case DepthFault::kJump:
      return "jump";
    case DepthFault::kStuck:
      return "stuck";
    case DepthFault::kDisagree:
      return "disagrees";
    case DepthFault::kNoData:
      return "no_data";
  }
  return "unknown";
}

void DvlConfig::validate() const {
  if (!lever_arm.allFinite() || lever_arm.norm() > 10.0) {
    throw std::invalid_argument("nav filter: dvl lever_arm must be finite and within 10 m");
  }
  if (!mounting.coeffs().allFinite() || std::abs(mounting.norm() - 1.0) > 1e-3) {
    throw std::invalid_argument("nav filter: dvl mounting must be a unit quaternion");
  }
  checkRange("dvl min_beams", min_beams, 3, 4);
  checkRange("dvl min_altitude", min_altitude, 0.0, 50.0, "m");
  checkRange("dvl max_altitude", max_altitude, min_altitude, 1000.0, "m");
  checkRange("dvl max_speed", max_speed, 0.1, 20.0, "m/s");
  checkRange("dvl three_beam_inflation", three_beam_inflation, 1.0, 10.0);
}

void NavFilterConfig::validate() const {
  odom.validate();
  depth.validate();
  usbl.validate();
  dvl.validate();
  if (!initial_position.allFinite()) {
    throw std::invalid_argument("nav filter: initial_position must be finite");
  }
  checkRange("initial_horizontal_sigma", initial_horizontal_sigma, 0.0, 1e4, "m");
  checkRange("max_imu_step", max_imu_step, 1e-4, 1.0, "s");
  checkRange("max_imu_hold", max_imu_hold, 1e-3, 10.0, "s");
  checkRange("max_imu_gap", max_imu_gap, std::max(max_imu_step, max_imu_hold), 600.0, "s");
  checkRange("gap_accel_sigma", gap_accel_sigma, 0.0, 10.0, "m/s^2");
  checkRange("max_measurement_lag", max_measurement_lag, 0.0, 10.0, "s");
  checkRange("history_interval", history_interval, 1e-3, 1.0, "s");
  checkRange("dvl_lock_timeout", dvl_lock_timeout, 0.01, 60.0, "s");
  checkRange("aided_timeout", aided_timeout, 0.1, 3600.0, "s");
  checkRange("restore_speed_sigma", restore_speed_sigma, 0.0, 10.0, "m/s");
  checkRange("restore_drag_per_mass", restore_drag_per_mass, 0.0, 100.0, "1/m");
}

NavFilter::NavFilter(const NavFilterConfig& config)
    : config_(config), odom_(config.odom), depth_(config.depth, config.water), usbl_(config.usbl) {
  config_.validate();
  force_ = Eigen::Vector3d(0.0, 0.0, config_.odom.gravity);
}

void NavFilter::initialize(double stamp, const Eigen::Vector3d& position, double horizontal_sigma) {
  OdomFilter::Covariance p = OdomFilter::Covariance::Zero();
  // odom starts at the map position with zero uncertainty relative to itself; the map
  // uncertainty lives in the offset filter. Depth is unknown until the first pressure.
  p(2, 2) = 100.0;
  const double sv = config_.odom.initial_velocity_sigma;
  const double sb = config_.odom.initial_bias_sigma;
  p.block<3, 3>(3, 3).diagonal().setConstant(sv * sv);
  p.block<3, 3>(6, 6).diagonal().setConstant(sb * sb);
  odom_.reset(position, Eigen::Vector3d::Zero(), p);
  stamp_ = stamp;
  history_.clear();
  OdomSnapshot now = snapshotNow();
  usbl_.reset(Eigen::Vector2d::Zero(),
              Eigen::Matrix2d::Identity() * horizontal_sigma * horizontal_sigma, now);
  history_.push_back(now);
  counters_ = NavStatus();
  last_dvl_stamp_ = -1e300;
  initialized_ = true;
}

OdomSnapshot NavFilter::snapshotNow() const {
  OdomSnapshot s;
  s.stamp = stamp_;
  s.position = odom_.position();
  s.covariance_xy = odom_.covariance().block<2, 2>(0, 0);
  s.attitude = attitude_;
  return s;
}

void NavFilter::recordHistory(bool force) {
  if (!force && !history_.empty() && stamp_ - history_.back().stamp < config_.history_interval) {
    return;
  }
  history_.push_back(snapshotNow());
  const double keep = config_.usbl.max_fix_age + 1.0;
  while (history_.size() > 2 && history_.front().stamp < stamp_ - keep) history_.pop_front();
}

bool NavFilter::snapshotAt(double stamp, OdomSnapshot* out) const {
  if (history_.empty()) return false;
  if (stamp >= history_.back().stamp) {
    // Newer than the last record: the current state (the fix time runs slightly ahead of the
    // last AHRS sample at most by a sample period).
    *out = snapshotNow();
    return stamp - stamp_ < 1.0;
  }
  if (stamp < history_.front().stamp) return false;
  auto upper = std::upper_bound(history_.begin(), history_.end(), stamp,
                                [](double t, const OdomSnapshot& s) { return t < s.stamp; });
  auto lower = upper - 1;
  const double span = upper->stamp - lower->stamp;
  const double f = span > 0.0 ? (stamp - lower->stamp) / span : 0.0;
  out->stamp = stamp;
  out->position = lower->position + f * (upper->position - lower->position);
  out->covariance_xy = lower->covariance_xy + f * (upper->covariance_xy - lower->covariance_xy);
  out->attitude = lower->attitude.slerp(f, upper->attitude);
  return true;
}

void NavFilter::addImu(const ImuSample& sample) {
  if (!std::isfinite(sample.stamp) || !sample.orientation.coeffs().allFinite() ||
      !sample.angular_velocity.allFinite() || !sample.linear_acceleration.allFinite() ||
      sample.orientation.norm() < 0.5) {
    return;
  }
  if (!initialized_) {
    initialize(sample.stamp, config_.initial_position, config_.initial_horizontal_sigma);
  }
  const Eigen::Quaterniond q = sample.orientation.normalized();
  if (!have_imu_) {
    have_imu_ = true;
    attitude_ = q;
    rotation_ = q.toRotationMatrix();
    rate_ = sample.angular_velocity;
    force_ = sample.linear_acceleration;
    if (sample.stamp > stamp_) stamp_ = sample.stamp;
    return;
  }
  double dt = sample.stamp - stamp_;
  if (!(dt > 0.0)) return;  // duplicate or out of order: the state is already past it
  attitude_ = q;
  rotation_ = q.toRotationMatrix();
  rate_ = sample.angular_velocity;
  force_ = sample.linear_acceleration;
  const double held = dt > config_.max_imu_gap ? 0.0 : std::min(dt, config_.max_imu_hold);
  double bridged = dt - held;
  if (bridged > 0.0) {
    // Samples are missing: do not extrapolate this one's force over the gap; bridge the part
    // before max_imu_hold at constant velocity (gravity-compensated force) and add the
    // covariance of the vehicle's unknown acceleration over it.
    const Eigen::Vector3d hover_force =
        rotation_.transpose() * Eigen::Vector3d(0.0, 0.0, config_.odom.gravity) + odom_.bias();
    const double gap = bridged;
    while (bridged > 0.0) {
      const double step = std::min(bridged, config_.max_imu_step);
      odom_.predict(step, rotation_, hover_force);
      bridged -= step;
    }
    odom_.addUnknownAcceleration(gap, config_.gap_accel_sigma);
  }
  for (double rest = held; rest > 0.0;) {
    const double step = std::min(rest, config_.max_imu_step);
    odom_.predict(step, rotation_, force_);
    rest -= step;
  }
  stamp_ = sample.stamp;
  recordHistory(false);
  if (stamp_ - last_flush_stamp_ >= 1.0) {
    last_flush_stamp_ = stamp_;
    handleReports(usbl_.flush(snapshotNow()));
  }
}

bool NavFilter::addDvl(const DvlSample& sample) {
  if (!initialized_ || !have_imu_) return false;
  if (!std::isfinite(sample.stamp) || sample.stamp < stamp_ - config_.max_measurement_lag) {
    return false;
  }
  const int beams =
      static_cast<int>(std::count(sample.beam_valid.begin(), sample.beam_valid.end(), true));
  if (!sample.velocity_valid || !sample.velocity.allFinite() || beams < config_.dvl.min_beams ||
      sample.velocity.norm() > config_.dvl.max_speed) {
    return false;
  }
  if (sample.altitude >= 0.0 &&
      (sample.altitude < config_.dvl.min_altitude || sample.altitude > config_.dvl.max_altitude)) {
    return false;
  }
  // v_dvl = v_base + w x r in base_link, so the base_link velocity removes the lever-arm term.
  const Eigen::Vector3d v_body =
      config_.dvl.mounting * sample.velocity - rate_.cross(config_.dvl.lever_arm);
  const Eigen::Vector3d v_world = rotation_ * v_body;
  const double inflation = beams == 3 ? config_.dvl.three_beam_inflation : 1.0;
  const bool fused = odom_.updateVelocity(v_world, odom_.dvlNoise(v_world.norm(), inflation));
  if (fused) {
    last_dvl_stamp_ = std::max(last_dvl_stamp_, sample.stamp);
  } else {
    ++counters_.dvl_rejected;
  }
  return fused;
}

bool NavFilter::addPressure(const PressureSample& sample) {
  if (!initialized_ || !std::isfinite(sample.stamp) ||
      sample.stamp < stamp_ - config_.max_measurement_lag) {
    return false;
  }
  const auto m = depth_.addSample(sample, attitude_, odom_.position().z());
  if (!m) return false;
  return odom_.updateZ(m->z, m->variance);
}

void NavFilter::addUsbl(const UsblFix& fix) {
  if (!initialized_) return;
  OdomSnapshot at_fix;
  if (!snapshotAt(fix.stamp, &at_fix)) {
    FixReport r;
    r.stamp = fix.stamp;
    r.verdict = FixVerdict::kRejectedOld;
    handleReports({r});
    return;
  }
  handleReports(usbl_.addFix(fix, at_fix, snapshotNow()));
}

void NavFilter::handleReports(const std::vector<FixReport>& reports) {
  for (const auto& r : reports) {
    if (r.verdict == FixVerdict::kAccepted) {
      ++counters_.fixes_accepted;
      if (r.reacquired && counters_.fixes_rejected > 0) {
        // Reported rejected earlier, accepted now by re-acquisition.
        --counters_.fixes_rejected;
        if (counters_.fixes_rejected_gate > 0) {
          --counters_.fixes_rejected_gate;
        } else if (counters_.fixes_rejected_bias > 0) {
          --counters_.fixes_rejected_bias;
        }
      }
    } else if (r.verdict != FixVerdict::kPending) {
      ++counters_.fixes_rejected;
      switch (r.verdict) {
        case FixVerdict::kRejectedGate:
          ++counters_.fixes_rejected_gate;
          break;
        case FixVerdict::kRejectedBias:
          ++counters_.fixes_rejected_bias;
          break;
        case FixVerdict::kRejectedZone:
          ++counters_.fixes_rejected_zone;
          break;
        default:
          ++counters_.fixes_rejected_other;
          break;
      }
    }
    reports_.push_back(r);
  }
}

std::vector<FixReport> NavFilter::takeFixReports() {
  std::vector<FixReport> out;
  out.swap(reports_);
  return out;
}

NavState NavFilter::state() const {
  NavState s;
  s.stamp = stamp_;
  const OdomSnapshot now = snapshotNow();
  s.position_odom = odom_.position();
  s.map_to_odom = usbl_.offset(now.position.head<2>());
  s.position = s.position_odom;
  s.position.head<2>() += s.map_to_odom;
  s.velocity = odom_.velocity();
  s.orientation = attitude_;
  s.angular_velocity = rate_;
  s.accel_bias = odom_.bias();
  const auto& p = odom_.covariance();
  s.position_covariance = p.block<3, 3>(0, 0);
  s.position_covariance.block<2, 2>(0, 0) = usbl_.covariance(now);
  s.velocity_covariance = p.block<3, 3>(3, 3);
  NavStatus st = counters_;
  st.time_since_dvl = stamp_ - last_dvl_stamp_;
  st.dvl_lock = st.time_since_dvl <= config_.dvl_lock_timeout;
  st.accel_only = !st.dvl_lock;
  const double last_fix = usbl_.lastAcceptedStamp();
  st.time_since_fix = last_fix >= 0.0 ? stamp_ - last_fix : -1.0;
  st.aided = last_fix >= 0.0 && st.time_since_fix <= config_.aided_timeout;
  st.drift_sigma = std::sqrt(std::max(0.0, s.position_covariance.block<2, 2>(0, 0).trace()));
  st.distance_travelled = odom_.distance();
  st.heading_error = usbl_.headingError();
  st.heading_error_sigma = usbl_.headingErrorSigma();
  st.scale_error = usbl_.scaleError();
  st.scale_error_sigma = usbl_.scaleErrorSigma();
  st.depth_fault = {depth_.fault(0), depth_.fault(1)};
  s.status = st;
  return s;
}

Checkpoint NavFilter::checkpoint() const {
  Checkpoint c;
  c.stamp = stamp_;
  c.state = odom_.state();
  c.covariance = odom_.covariance();
  c.distance = odom_.distance();
  c.usbl = usbl_.persisted();
  c.fixes_accepted = counters_.fixes_accepted;
  c.fixes_rejected = counters_.fixes_rejected;
  return c;
}

void NavFilter::restore(const Checkpoint& checkpoint, double now) {
  const double lost = std::max(0.0, now - checkpoint.stamp);
  OdomFilter::State x = checkpoint.state;
  OdomFilter::Covariance p = checkpoint.covariance;
  // Motion over the time lost. Coasting under quadratic drag, dv/dt = -c |v| v, gives
  // v(t) = v0 / (1 + c |v0| t) and a displacement v0 * ln(1 + c |v0| t) / (c |v0|): an effective
  // time `reach` (= lost at constant velocity, c = 0) and a velocity factor `decay`.
  // F = [I reach*I 0; 0 decay*I 0; 0 0 I].
  const double c = config_.restore_drag_per_mass;
  const double speed = x.segment<3>(3).norm();
  double reach = lost, decay = 1.0;
  if (c > 0.0 && speed > 1e-6) {
    const double u = c * speed * lost;
    reach = std::log1p(u) / (c * speed);
    decay = 1.0 / (1.0 + u);
  }
  OdomFilter::Covariance f = OdomFilter::Covariance::Identity();
  f.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity() * reach;
  f.block<3, 3>(3, 3) = Eigen::Matrix3d::Identity() * decay;
  x.segment<3>(0) += reach * x.segment<3>(3);
  x.segment<3>(3) *= decay;
  p = f * p * f.transpose();
  const double sv = config_.restore_speed_sigma;
  for (int i = 0; i < 3; ++i) {
    p(i, i) += sv * sv * lost * lost;
    p(i + 3, i + 3) += sv * sv;
  }
  odom_.setState(x, p, checkpoint.distance + reach * std::hypot(x(3), x(4)) / decay);
  usbl_.restorePersisted(checkpoint.usbl);
  stamp_ = std::max(now, checkpoint.stamp);
  have_imu_ = false;
  initialized_ = true;
  counters_ = NavStatus();
  counters_.fixes_accepted = checkpoint.fixes_accepted;
  counters_.fixes_rejected = checkpoint.fixes_rejected;
  last_dvl_stamp_ = -1e300;
  history_.clear();
  recordHistory(true);
}

}  // namespace endurance_nav
