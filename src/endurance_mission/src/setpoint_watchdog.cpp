#include "endurance_mission/setpoint_watchdog.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "endurance_common/params.h"

namespace endurance_mission {

namespace {

std::string fmt(double v) { return endurance_common::formatNumber(v, 4); }

constexpr double kGradientStep = 1.0;  // [m] central differences of the hazards' distances
constexpr double kCloserBy = 1e-6;     // [m] "closer" means closer by more than this

}  // namespace

const char* ruleName(WatchdogRule rule) {
  switch (rule) {
    case WatchdogRule::kNonFinite:
      return "non_finite";
    case WatchdogRule::kInvalidMode:
      return "invalid_mode";
    case WatchdogRule::kStaleOdometry:
      return "stale_odometry";
    case WatchdogRule::kDepthFloor:
      return "depth_floor";
    case WatchdogRule::kDepthCeiling:
      return "depth_ceiling";
    case WatchdogRule::kHeaveCeiling:
      return "heave_ceiling";
    case WatchdogRule::kSpeed:
      return "speed";
    case WatchdogRule::kShore:
      return "shore";
    case WatchdogRule::kGlacier:
      return "glacier";
  }
  return "?";
}

void WatchdogConfig::validate() const {
  using endurance_common::checkRange;
  using endurance_common::Range;
  checkRange("odom_timeout", odom_timeout, Range::closed(0.01, 10.0), "s");
  checkRange("lookahead", lookahead, Range::aboveTo(0.0, 30.0), "s");
  checkRange("max_transit_depth", envelope.max_transit_depth,
             Range::aboveTo(envelope.min_transit_depth, 100.0), "m");
  checkRange("max_transit_speed", envelope.max_transit_speed, Range::aboveTo(0.0, 2.0), "m/s");
  checkRange("shore_keep_out", envelope.shore_keep_out, Range::closed(0.0, 1000.0), "m");
  checkRange("glacier_keep_out", envelope.glacier_keep_out, Range::closed(0.0, 1000.0), "m");
  checkRange("hole_zone_radius", envelope.hole_zone_radius, Range::closed(0.0, 200.0), "m");
}

std::string WatchdogVerdict::summary() const {
  std::string s;
  for (std::size_t i = 0; i < rules.size(); ++i) {
    s += (s.empty() ? "" : "; ") + std::string(ruleName(rules[i])) + ": " + reasons[i];
  }
  return s;
}

SetpointWatchdog::SetpointWatchdog(std::shared_ptr<const LakeMap> map, const WatchdogConfig& config)
    : map_(std::move(map)), config_(config) {
  if (!map_) throw std::invalid_argument("SetpointWatchdog: no lake map");
  config_.validate();
}

WatchdogSetpoint SetpointWatchdog::safeSetpoint() {
  WatchdogSetpoint s;
  s.depth_mode = WatchdogSetpoint::kDepthIdle;
  s.heading_mode = WatchdogSetpoint::kHeadingRate;
  return s;  // every velocity zero
}

bool SetpointWatchdog::updateOdometry(double t, const Eigen::Vector3d& position, double yaw) {
  if (!std::isfinite(t) || !position.allFinite() || !std::isfinite(yaw)) return false;
  have_odom_ = true;
  odom_time_ = t;
  position_ = position;
  yaw_ = yaw;
  return true;
}

double SetpointWatchdog::odometryAge(double t) const {
  return have_odom_ ? t - odom_time_ : std::numeric_limits<double>::infinity();
}

bool SetpointWatchdog::odometryFresh(double t) const {
  return odometryAge(t) <= config_.odom_timeout;
}

double SetpointWatchdog::hazardDistance(int hazard, const Eigen::Vector2d& p) const {
  return hazard == 0 ? map_->marginDistance(p) : map_->glacierDistance(p);
}

bool SetpointWatchdog::closesOn(int hazard, const Eigen::Vector2d& p,
                                const Eigen::Vector2d& v) const {
  const double keep_out =
      hazard == 0 ? config_.envelope.shore_keep_out : config_.envelope.glacier_keep_out;
  const double now = hazardDistance(hazard, p);
  // The path over the look-ahead, sampled so that a thin keep-out is not stepped over.
  const double length = v.norm() * config_.lookahead;
  const int steps = std::max(1, static_cast<int>(std::ceil(length / 5.0)));
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector2d q = p + v * (config_.lookahead * i / steps);
    const double d = hazardDistance(hazard, q);
    if (d < keep_out && d < now - kCloserBy) return true;
  }
  return false;
}

Eigen::Vector2d SetpointWatchdog::awayFrom(int hazard, const Eigen::Vector2d& p) const {
  const double h = kGradientStep;
  const Eigen::Vector2d dx(h, 0.0), dy(0.0, h);
  Eigen::Vector2d g((hazardDistance(hazard, p + dx) - hazardDistance(hazard, p - dx)) / (2 * h),
                    (hazardDistance(hazard, p + dy) - hazardDistance(hazard, p - dy)) / (2 * h));
  if (!g.allFinite() || g.norm() < 1e-6) return Eigen::Vector2d::Zero();
  return g.normalized();
}

void SetpointWatchdog::applyKeepOuts(WatchdogSetpoint* sp, WatchdogVerdict* verdict) const {
  const Eigen::Vector2d p = position_.head<2>();
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  const Eigen::Vector2d v(c * sp->surge - s * sp->sway, s * sp->surge + c * sp->sway);  // map
  if (v.squaredNorm() == 0.0) return;
  Eigen::Vector2d out = v;
  bool any = false;
  for (int hazard = 0; hazard < 2; ++hazard) {
    if (!closesOn(hazard, p, out)) continue;
    any = true;
    const Eigen::Vector2d n = awayFrom(hazard, p);
    const double toward = out.dot(n);
    const bool shore = hazard == 0;
    const double distance = hazardDistance(hazard, p);
    const double keep_out =
        shore ? config_.envelope.shore_keep_out : config_.envelope.glacier_keep_out;
    std::string reason = std::string(distance < keep_out ? "inside" : "within the look-ahead of") +
                         " the " + fmt(keep_out) + " m keep-out from the " +
                         (shore ? "shore" : "glacier face") + " (" + fmt(distance) + " m away): ";
    if (n.squaredNorm() > 0.0 && toward < 0.0) {
      out -= toward * n;
      reason += "the " + fmt(-toward) + " m/s toward it removed";
    } else {
      out.setZero();
      reason += "horizontal motion removed";
    }
    verdict->rules.push_back(shore ? WatchdogRule::kShore : WatchdogRule::kGlacier);
    verdict->reasons.push_back(reason);
  }
  if (!any) return;
  if (out.squaredNorm() > 0.0 && (closesOn(0, p, out) || closesOn(1, p, out))) {
    out.setZero();
    verdict->reasons.back() +=
        "; what remained still closed on a keep-out: horizontal motion "
        "removed";
  }
  sp->surge = c * out.x() + s * out.y();
  sp->sway = -s * out.x() + c * out.y();
}

WatchdogVerdict SetpointWatchdog::check(const WatchdogSetpoint& in, double t) {
  ++checked_;
  WatchdogVerdict verdict;
  verdict.setpoint = in;
  WatchdogSetpoint& sp = verdict.setpoint;
  const Envelope& env = config_.envelope;
  auto note = [&](WatchdogRule rule, std::string reason) {
    verdict.rules.push_back(rule);
    verdict.reasons.push_back(std::move(reason));
  };
  auto finish = [&]() {
    if (verdict.changed()) ++changed_;
    for (WatchdogRule r : verdict.rules) ++counts_[static_cast<int>(r)];
    return verdict;
  };

  bool finite = true;
  for (double f : {in.surge, in.sway, in.heave, in.yaw_rate, in.depth, in.heading}) {
    finite = finite && std::isfinite(f);
  }
  if (!finite) {
    sp = safeSetpoint();
    note(WatchdogRule::kNonFinite, "a field is NaN or infinite: the safe setpoint instead");
    return finish();
  }
  if (in.depth_mode > WatchdogSetpoint::kDepthIdle ||
      in.heading_mode > WatchdogSetpoint::kHeadingHold) {
    sp = safeSetpoint();
    note(WatchdogRule::kInvalidMode,
         "depth_mode " + std::to_string(in.depth_mode) + " (allowed 0, 1, 2) / heading_mode " +
             std::to_string(in.heading_mode) + " (allowed 0, 1): the safe setpoint instead");
    return finish();
  }
  if (!odometryFresh(t)) {
    sp = safeSetpoint();
    note(WatchdogRule::kStaleOdometry, (have_odom_ ? "no odometry for " + fmt(odometryAge(t)) + " s"
                                                   : std::string("no odometry yet")) +
                                           " (timeout " + fmt(config_.odom_timeout) +
                                           " s): the safe setpoint instead");
    return finish();
  }

  const double depth_now = -position_.z();
  const double hole_distance = (position_.head<2>() - map_->hole()).norm();
  const bool in_hole_zone = hole_distance <= env.hole_zone_radius;
  if (sp.depth_mode == WatchdogSetpoint::kDepthHold) {
    if (sp.depth > env.max_transit_depth) {
      note(WatchdogRule::kDepthCeiling, "hold depth " + fmt(sp.depth) +
                                            " m deeper than max_transit_depth: clamped to " +
                                            fmt(env.max_transit_depth) + " m");
      sp.depth = env.max_transit_depth;
    } else if (sp.depth < env.min_transit_depth && !in_hole_zone) {
      note(WatchdogRule::kDepthFloor,
           "hold depth " + fmt(sp.depth) + " m shallower than min_transit_depth " +
               fmt(env.min_transit_depth) + " m " + fmt(hole_distance) +
               " m from the hole (outside hole_zone_radius " + fmt(env.hole_zone_radius) +
               " m): clamped to " + fmt(env.min_transit_depth) + " m");
      sp.depth = env.min_transit_depth;
    }
  } else if (sp.depth_mode == WatchdogSetpoint::kDepthVelocity && sp.heave < 0.0) {
    const double ahead = depth_now - sp.heave * config_.lookahead;
    if (ahead > env.max_transit_depth) {
      note(WatchdogRule::kHeaveCeiling, "heave " + fmt(sp.heave) + " m/s at " + fmt(depth_now) +
                                            " m would pass " + "max_transit_depth " +
                                            fmt(env.max_transit_depth) + " m within " +
                                            fmt(config_.lookahead) + " s: heave 0");
      sp.heave = 0.0;
    }
  }

  const double speed = std::hypot(sp.surge, sp.sway);
  if (speed > env.max_transit_speed) {
    const double k = env.max_transit_speed / speed;
    note(WatchdogRule::kSpeed, "horizontal speed " + fmt(speed) + " m/s above max_transit_speed: " +
                                   "scaled to " + fmt(env.max_transit_speed) + " m/s");
    sp.surge *= k;
    sp.sway *= k;
  }
  if (!in_hole_zone) applyKeepOuts(&sp, &verdict);
  return finish();
}

}  // namespace endurance_mission
