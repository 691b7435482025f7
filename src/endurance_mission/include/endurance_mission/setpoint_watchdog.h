// The setpoint watchdog: sits between every setpoint source (the executive, the Dock action
// server, scripted paths) and the vehicle controller, so that no bug in a source can drive the
// vehicle out of the safety envelope. Each setpoint is checked against the vehicle's last pose and
// the survey map, and passes changed only as far as a rule requires. ROS-free.
//
// Rules, in the order applied (each change is reported with the rule and the reason):
// 1. non_finite: a NaN or infinite field -> the safe setpoint.
// 2. invalid_mode: a depth_mode or heading_mode the controller does not know -> the safe setpoint.
// 3. stale_odometry: no pose for longer than odom_timeout (or none yet) -> the safe setpoint.
//    The safe setpoint: no horizontal motion, no yaw rate, vertical thrusters idle
//    (DEPTH_MODE_IDLE): the buoyant vehicle floats up against the ice, the safe state under ice.
// 4. depth_ceiling: a hold depth deeper than max_transit_depth -> max_transit_depth (everywhere).
//    depth_floor: a hold depth shallower than min_transit_depth -> min_transit_depth, except
//    within hole_zone_radius of the melt hole (the descent and the ascent pass through the ice).
//    heave_ceiling: a downward velocity-mode heave that would take the vehicle deeper than
//    max_transit_depth within the look-ahead -> heave 0 (upward heave and IDLE always pass).
// 5. speed: horizontal speed above max_transit_speed -> scaled down to it (direction kept).
// 6. shore / glacier (not within hole_zone_radius of the hole): horizontal motion that would,
//    at the commanded velocity over the look-ahead, end inside the keep-out (shore_keep_out from
//    the shore, glacier_keep_out from the glacier face) closer to the hazard than the vehicle is
//    now -> the component of the velocity toward the hazard (along the gradient of its distance)
//    is removed; if what remains still closes on a hazard inside its keep-out within the
//    look-ahead (a corner, a curved shore), the whole horizontal command is removed. Motion away
//    from a hazard, along it outside the keep-out, and rotation always pass, so a vehicle inside
//    a keep-out can always leave it. Heave and heading are not touched by this rule.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "endurance_mission/lake_map.h"
#include "endurance_mission/mission_plan.h"

namespace endurance_mission {

/// A velocity setpoint as endurance_msgs/VelocitySetpoint carries it (same fields, same mode
/// values), so that unknown modes can be seen.
struct WatchdogSetpoint {
  static constexpr std::uint8_t kDepthVelocity = 0;
  static constexpr std::uint8_t kDepthHold = 1;
  static constexpr std::uint8_t kDepthIdle = 2;
  static constexpr std::uint8_t kHeadingRate = 0;
  static constexpr std::uint8_t kHeadingHold = 1;

  double surge = 0.0;     // [m/s] base_link x
  double sway = 0.0;      // [m/s] base_link y
  double heave = 0.0;     // [m/s] world up, with kDepthVelocity
  double yaw_rate = 0.0;  // [rad/s], with kHeadingRate
  std::uint8_t depth_mode = kDepthIdle;
  double depth = 0.0;  // [m] positive down, with kDepthHold
  std::uint8_t heading_mode = kHeadingRate;
  double heading = 0.0;  // [rad] ENU yaw, with kHeadingHold
};

enum class WatchdogRule : int {
  kNonFinite = 0,
  kInvalidMode,
  kStaleOdometry,
  kDepthFloor,
  kDepthCeiling,
  kHeaveCeiling,
  kSpeed,
  kShore,
  kGlacier,
};
constexpr int kWatchdogRuleCount = 9;

/// "non_finite", "invalid_mode", "stale_odometry", "depth_floor", "depth_ceiling",
/// "heave_ceiling", "speed", "shore", "glacier".
const char* ruleName(WatchdogRule rule);

struct WatchdogConfig {
  Envelope envelope;
  double odom_timeout = 0.5;  // [s] [0.01, 10]
  double lookahead = 3.0;     // [s] (0, 30]: commanded velocity x lookahead = the path checked
  /// Throws endurance_common::ParamError naming the field and its range.
  void validate() const;
};

struct WatchdogVerdict {
  WatchdogSetpoint setpoint;         // what passes to the controller
  std::vector<WatchdogRule> rules;   // the rules that changed it, in the order applied
  std::vector<std::string> reasons;  // one per rule, e.g. "hold depth 20 m deeper than ..."
  bool changed() const { return !rules.empty(); }
  /// "rule: reason; rule: reason".
  std::string summary() const;
};

class SetpointWatchdog {
 public:
  /// Throws endurance_common::ParamError for an invalid config; `map` must not be null.
  SetpointWatchdog(std::shared_ptr<const LakeMap> map, const WatchdogConfig& config);

  /// The vehicle's pose in map (position, z up; ENU yaw) at time t [s]. A non-finite pose is
  /// ignored (returns false): it does not refresh the odometry.
  bool updateOdometry(double t, const Eigen::Vector3d& position, double yaw);
  /// Checks a setpoint received at time t [s].
  WatchdogVerdict check(const WatchdogSetpoint& setpoint, double t);

  /// No horizontal motion, no yaw rate, vertical thrusters idle.
  static WatchdogSetpoint safeSetpoint();

  bool odometryFresh(double t) const;
  /// [s] since the last pose; +infinity when none yet.
  double odometryAge(double t) const;
  std::uint64_t checked() const { return checked_; }
  std::uint64_t changedCount() const { return changed_; }
  std::uint64_t count(WatchdogRule rule) const { return counts_[static_cast<int>(rule)]; }
  const WatchdogConfig& config() const { return config_; }

 private:
  // The hazards' distance functions: 0 = shore, 1 = glacier.
  double hazardDistance(int hazard, const Eigen::Vector2d& p) const;
  // Whether horizontal velocity v (map) closes on `hazard` inside its keep-out within the
  // look-ahead.
  bool closesOn(int hazard, const Eigen::Vector2d& p, const Eigen::Vector2d& v) const;
  // Unit gradient of the hazard's distance at p (away from the hazard); zero when flat.
  Eigen::Vector2d awayFrom(int hazard, const Eigen::Vector2d& p) const;
  void applyKeepOuts(WatchdogSetpoint* sp, WatchdogVerdict* verdict) const;

  std::shared_ptr<const LakeMap> map_;
  WatchdogConfig config_;
  bool have_odom_ = false;
  double odom_time_ = 0.0;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  double yaw_ = 0.0;
  std::uint64_t checked_ = 0;
  std::uint64_t changed_ = 0;
  std::array<std::uint64_t, kWatchdogRuleCount> counts_{};
};

}  // namespace endurance_mission
