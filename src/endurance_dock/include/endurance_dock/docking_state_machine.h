#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "endurance_dock/controllers.h"
#include "endurance_dock/spiral_planner.h"

namespace endurance_dock {

enum class DockMode { kAscend, kDescend };
enum class DockState { kIdle, kSearch, kTrack, kAscend, kDescend, kDone, kAborted };
enum class AbortCause { kNone, kNotFound, kLost, kPreempted, kRejected };

const char* toString(DockState state);

struct DockParams {
  SpiralParams spiral;
  LateralParams lateral;
  VerticalParams vertical;
  double ice_depth = 3.5;  // [m] depth of the ice underside around the hole
  /// [m] depth of the target light; it hangs above the hole looking down the shaft, so < 0.
  double light_depth = -0.5;
  /// [m] ASCEND is done at or above this base_link depth: the 1.6 m hull floats with its top at
  /// the water line at 0.8 m, so 0.9 m is the hull top 0.1 m below it, inside the hole.
  double surface_depth = 0.9;
  double descend_depth = 8.0;       // [m] DESCEND default stop depth
  double search_speed = 0.3;        // [m/s] along the spiral
  double waypoint_tolerance = 0.4;  // [m] a waypoint is reached within this distance
  /// Light unseen this long: TRACK returns to SEARCH around here; ASCEND/DESCEND below the ice
  /// return to TRACK; inside the hole the action aborts (the vehicle must not rise blind). [s]
  double lost_timeout = 3.0;
  /// A target whose last observation is older than this is stale: treated as no light (no
  /// steering toward it), and the lost timer runs from that observation, not from the answer.
  /// The tracker's own max_age (1 s) plus the detector-to-controller latency. [s]
  double max_light_age = 1.2;
  /// Camera above base_link along the vehicle's z axis (endurance.urdf camera_up_link). [m]
  double camera_height = 0.85;
  /// Hull top above base_link: lateral_sigma counts only while the hull top is above the ice
  /// underside, inside the hole. [m]
  double hull_top = 0.8;

  std::string validate() const;
};

struct DockGoal {
  DockMode mode = DockMode::kAscend;
  Eigen::Vector2d hole{0.0, 0.0};   // [m] map x, y where navigation believes the hole is
  double distance_travelled = 0.0;  // [m] on dead reckoning since the last fix of the hole
  double search_radius_max = 0.0;   // [m] 0 = from the drift model
  int max_spirals = 0;              // 0 = params.spiral.max_spirals
  double target_depth = 0.0;        // [m] DESCEND stop depth, 0 = params.descend_depth
};

struct DockInput {
  double stamp = 0.0;                  // [s]
  Eigen::Vector2d position{0.0, 0.0};  // [m] map x, y estimate
  double yaw = 0.0;                    // [rad] ENU heading of base_link
  double depth = 0.0;                  // [m] positive down
  double roll = 0.0;                   // [rad] of base_link (for the camera's line of sight)
  double pitch = 0.0;                  // [rad]
  bool light_found = false;            // tracker identified the blinking light
  double light_age = 0.0;              // [s] since the light's last observation (LightTarget.age)
  double theta_x = 0.0;                // [rad] see Angles
  double theta_y = 0.0;                // [rad]
};

struct DockCommand {
  enum class Vertical { kHold, kVelocity, kIdle };
  DockState state = DockState::kIdle;
  double surge = 0.0;  // [m/s] base_link x
  double sway = 0.0;   // [m/s] base_link y
  Vertical vertical = Vertical::kHold;
  double heave = 0.0;       // [m/s] world up, with kVelocity
  double hold_depth = 0.0;  // [m] with kHold
  int spiral_index = 0;
  double spiral_radius = 0.0;  // [m]
};

/// The docking behaviour, ROS-free: SEARCH (spiral) -> TRACK (centre the light) -> ASCEND or
/// DESCEND -> DONE, or ABORTED with a cause and a message. step() is called at the control rate.
class DockingStateMachine {
 public:
  /// Throws std::invalid_argument when params.validate() fails.
  explicit DockingStateMachine(const DockParams& params = DockParams());

  /// Empty string when accepted; otherwise the reason (the state becomes ABORTED/kRejected).
  std::string start(const DockGoal& goal, const DockInput& now);
  DockCommand step(const DockInput& in);
  /// Hover in place; the state becomes ABORTED with cause kPreempted.
  DockCommand preempt(const DockInput& in);

  DockState state() const { return state_; }
  AbortCause abortCause() const { return cause_; }
  const std::string& message() const { return message_; }
  int spiralsFlown() const { return spirals_flown_; }
  const std::vector<Eigen::Vector2d>& spiralPath() const { return path_; }
  /// RMS horizontal offset of base_link from the light's vertical axis while the hull is inside
  /// the hole (hull top above the ice underside) and rising on a fresh observation, estimated
  /// from the view angles, the camera's height above base_link and the vehicle's roll and pitch.
  /// 0 when no such frame. [m]
  double lateralSigma() const;
  /// Horizontal offset (map x, y) of base_link from the light's axis, from one view. [m]
  static Eigen::Vector2d offsetFromLight(const DockInput& in, const DockParams& params);
  const DockParams& params() const { return params_; }

 private:
  void beginSpiral(const Eigen::Vector2d& centre, double depth);
  DockCommand hover(const DockInput& in) const;
  DockCommand centreOnLight(const DockInput& in);
  void abort(AbortCause cause, const std::string& message);

  DockParams params_;
  SpiralPlanner planner_;
  LateralPd lateral_;
  VerticalPid vertical_;
  DockGoal goal_;
  DockState state_ = DockState::kIdle;
  AbortCause cause_ = AbortCause::kNone;
  std::string message_;
  std::vector<Eigen::Vector2d> path_;
  std::size_t waypoint_ = 0;
  int spiral_index_ = 0;
  int spirals_flown_ = 0;
  int max_spirals_ = 1;
  double spiral_radius_ = 0.0;
  double search_depth_ = 0.0;
  double hold_depth_ = 0.0;
  double last_seen_ = 0.0;
  double sum_sq_offset_ = 0.0;
  int n_offset_ = 0;
};

}  // namespace endurance_dock
