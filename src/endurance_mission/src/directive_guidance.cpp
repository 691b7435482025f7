#include "endurance_mission/directive_guidance.h"

#include <algorithm>
#include <cmath>

namespace endurance_mission {

DirectiveGuidance::DirectiveGuidance(const GuidanceConfig& config) : c_(config) {}

Setpoint DirectiveGuidance::hold(const Eigen::Vector2d& anchor, const Eigen::Vector2d& position,
                                 double yaw) const {
  Eigen::Vector2d v = c_.hold_gain * (anchor - position);
  if (v.norm() > c_.hold_speed) v *= c_.hold_speed / v.norm();
  Setpoint sp;
  // map -> base_link (FLU): rotate by -yaw.
  sp.surge = std::cos(yaw) * v.x() + std::sin(yaw) * v.y();
  sp.sway = -std::sin(yaw) * v.x() + std::cos(yaw) * v.y();
  return sp;
}

bool DirectiveGuidance::update(const Directive& d, const Eigen::Vector2d& position, double yaw,
                               double depth, Setpoint* out) {
  const Directive::Motion previous = last_motion_;
  last_motion_ = d.motion;
  switch (d.motion) {
    case Directive::Motion::IDLE:
      follower_.reset();
      return false;
    case Directive::Motion::GOTO: {
      if (!follower_ || (d.target - goal_).norm() > 1e-6 || d.depth != goal_depth_ ||
          d.speed != goal_speed_) {
        Waypoint w;
        w.x = d.target.x();
        w.y = d.target.y();
        w.depth = d.depth;
        w.speed = d.speed;
        follower_ = std::make_unique<WaypointFollower>(std::vector<Waypoint>{w}, c_.follower);
        goal_ = d.target;
        goal_depth_ = d.depth;
        goal_speed_ = d.speed;
      }
      if (follower_->done()) {
        *out = hold(goal_, position, yaw);  // arrived: wait on the spot for the executive
        out->depth_mode = Setpoint::DepthMode::kHold;
        out->depth = d.depth;
        out->heading_mode = Setpoint::HeadingMode::kHold;
        out->heading = yaw;
      } else {
        *out = follower_->update(position, yaw);
      }
      return true;
    }
    case Directive::Motion::STOP:
      follower_.reset();
      *out = hold(d.target, position, yaw);
      out->depth_mode = Setpoint::DepthMode::kHold;
      out->depth = d.depth > 0.0 ? d.depth : depth;
      out->heading_mode = Setpoint::HeadingMode::kHold;
      out->heading = yaw;
      return true;
    case Directive::Motion::ICE_PICK:
      follower_.reset();
      if (previous != Directive::Motion::ICE_PICK) {
        anchor_ = position;
        anchor_heading_ = yaw;
      }
      *out = hold(anchor_, position, yaw);
      out->depth_mode = Setpoint::DepthMode::kIdle;
      out->heading_mode = Setpoint::HeadingMode::kHold;
      out->heading = anchor_heading_;
      return true;
  }
  return false;
}

}  // namespace endurance_mission
