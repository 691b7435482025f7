// Turns the executive's Directive into a velocity setpoint for the controller: GOTO flies a
// straight leg from where the vehicle is to the target (line-of-sight guidance of
// WaypointFollower), STOP holds a position at a depth, ICE_PICK holds the lateral position with
// the vertical thrusters idle so the buoyant vehicle floats up against the ice, IDLE sends nothing
// (the Dock or Profile action flies, or every thruster is off). ROS-free.
#pragma once

#include <Eigen/Core>

#include <memory>

#include "endurance_mission/executive.h"
#include "endurance_mission/vehicle_controller.h"
#include "endurance_mission/waypoint_follower.h"

namespace endurance_mission {

struct GuidanceConfig {
  FollowerConfig follower;
  double hold_gain = 0.1;    // [1/s] lateral position hold: speed per metre of offset
  double hold_speed = 0.15;  // [m/s] its limit
};

class DirectiveGuidance {
 public:
  explicit DirectiveGuidance(const GuidanceConfig& config);

  /// The setpoint for `d` at the vehicle's position (map), heading (ENU yaw) and depth; false when
  /// nothing is to be sent (IDLE).
  bool update(const Directive& d, const Eigen::Vector2d& position, double yaw, double depth,
              Setpoint* out);

 private:
  Setpoint hold(const Eigen::Vector2d& anchor, const Eigen::Vector2d& position, double yaw) const;

  GuidanceConfig c_;
  std::unique_ptr<WaypointFollower> follower_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Constant(1e300);
  double goal_depth_ = -1.0, goal_speed_ = -1.0;
  Directive::Motion last_motion_ = Directive::Motion::IDLE;
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();  // ICE_PICK: where it started
  double anchor_heading_ = 0.0;
};

}  // namespace endurance_mission
