#include "endurance_mission/waypoint_follower.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "endurance_common/params.h"

namespace endurance_mission {

void validate(const std::vector<Waypoint>& path, const FollowerConfig& c) {
  using endurance_common::checkRange;
  using endurance_common::Range;
  if (path.empty()) throw std::invalid_argument("waypoints: at least one waypoint is required");
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string f = "waypoints[" + std::to_string(i) + "]";
    const Waypoint& w = path[i];
    checkRange(f + ".x", w.x, Range::any(), "m");
    checkRange(f + ".y", w.y, Range::any(), "m");
    checkRange(f + ".depth", w.depth, 0.5, 60.0, "m");
    checkRange(f + ".speed", w.speed, Range::aboveTo(0.0, 1.0), "m/s");
  }
  checkRange("acceptance_radius", c.acceptance_radius, Range::positive(), "m");
  checkRange("lookahead", c.lookahead, Range::positive(), "m");
  checkRange("slowdown_radius", c.slowdown_radius, Range::atLeast(c.acceptance_radius),
             "m (at least acceptance_radius)");
  checkRange("max_heading_error", c.max_heading_error, Range::aboveTo(0.0, M_PI), "rad");
}

WaypointFollower::WaypointFollower(std::vector<Waypoint> path, const FollowerConfig& config)
    : path_(std::move(path)), c_(config) {
  validate(path_, c_);
}

Setpoint WaypointFollower::update(const Eigen::Vector2d& p, double yaw) {
  Setpoint sp;
  sp.heading_mode = Setpoint::HeadingMode::kHold;
  sp.heading = yaw;
  sp.depth_mode = Setpoint::DepthMode::kHold;
  if (!started_) {
    leg_start_ = p;
    started_ = true;
  }
  while (index_ < path_.size()) {
    const Eigen::Vector2d target(path_[index_].x, path_[index_].y);
    if ((target - p).norm() > c_.acceptance_radius) break;
    leg_start_ = target;
    ++index_;
  }
  if (done()) {
    sp.depth = path_.back().depth;
    return sp;  // hover at the last waypoint's depth
  }
  const Waypoint& w = path_[index_];
  const Eigen::Vector2d target(w.x, w.y);
  sp.depth = w.depth;
  // Line of sight: project onto the leg and look ahead along it.
  Eigen::Vector2d leg = target - leg_start_;
  const double leg_len = leg.norm();
  Eigen::Vector2d aim = target;
  if (leg_len > 1e-6) {
    leg /= leg_len;
    const double along = std::clamp((p - leg_start_).dot(leg), 0.0, leg_len);
    aim = leg_start_ + std::min(along + c_.lookahead, leg_len) * leg;
  }
  const Eigen::Vector2d to_aim = aim - p;
  sp.heading = std::atan2(to_aim.y(), to_aim.x());
  const double dist = (target - p).norm();
  double speed = w.speed * std::clamp(dist / c_.slowdown_radius, 0.0, 1.0);
  speed = std::max(speed, std::min(c_.min_speed, w.speed));
  const double heading_error = std::abs(wrapAngle(sp.heading - yaw));
  speed *= std::clamp(1.0 - heading_error / c_.max_heading_error, 0.0, 1.0);
  sp.surge = speed;
  return sp;
}

double WaypointFollower::length(const Eigen::Vector2d& start, const std::vector<Waypoint>& path) {
  double total = 0.0;
  Eigen::Vector2d prev = start;
  for (const Waypoint& w : path) {
    const Eigen::Vector2d p(w.x, w.y);
    total += (p - prev).norm();
    prev = p;
  }
  return total;
}

std::vector<Waypoint> outAndBack(double range, double bearing, double depth, double speed) {
  return {{range * std::cos(bearing), range * std::sin(bearing), depth, speed},
          {0.0, 0.0, depth, speed}};
}

std::vector<Waypoint> lawnmower(double lane_length, double spacing, int lanes, double bearing,
                                double depth, double speed) {
  std::vector<Waypoint> out;
  const Eigen::Vector2d along(std::cos(bearing), std::sin(bearing));
  const Eigen::Vector2d across(-along.y(), along.x());
  for (int i = 0; i < lanes; ++i) {
    const Eigen::Vector2d offset = across * (spacing * i);
    const Eigen::Vector2d a = offset, b = offset + along * lane_length;
    const bool forward = (i % 2) == 0;
    const Eigen::Vector2d first = forward ? a : b, second = forward ? b : a;
    out.push_back({first.x(), first.y(), depth, speed});
    out.push_back({second.x(), second.y(), depth, speed});
  }
  out.push_back({0.0, 0.0, depth, speed});
  return out;
}

}  // namespace endurance_mission
