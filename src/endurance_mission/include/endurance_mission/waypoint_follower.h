#pragma once
// Waypoint guidance for scripted paths (out-and-back, lawnmower) before the mission executive:
// line-of-sight steering along the leg from the previous waypoint to the next, heading hold toward
// the look-ahead point, surge speed reduced near each waypoint and when the heading error is large,
// depth held at the leg's depth. Produces a velocity setpoint for VehicleController. ROS-free.
#include <Eigen/Dense>

#include <string>
#include <vector>

#include "endurance_mission/vehicle_controller.h"

namespace endurance_mission {

struct Waypoint {
  double x = 0.0, y = 0.0;  // [m] map (ENU)
  double depth = 5.0;       // [m] positive down
  double speed = 0.4;       // [m/s] surge speed on the leg ending here
};

struct FollowerConfig {
  double acceptance_radius = 2.0;  // [m] waypoint reached inside this horizontal distance
  double lookahead = 8.0;          // [m] line-of-sight look-ahead distance along the leg
  double slowdown_radius = 6.0;    // [m] surge ramps down linearly inside this distance
  double min_speed = 0.08;         // [m/s] floor of the ramp so the vehicle always arrives
  double max_heading_error = 0.6;  // [rad] surge is zero beyond this heading error (turn first)
};

// Throws std::invalid_argument (endurance_common::ParamError) naming the field and its range
// when a waypoint or the config is out of range.
void validate(const std::vector<Waypoint>& path, const FollowerConfig& config);

class WaypointFollower {
 public:
  WaypointFollower(std::vector<Waypoint> path, const FollowerConfig& config);
  // Setpoint for the current position/heading; advances to the next waypoint when reached.
  Setpoint update(const Eigen::Vector2d& position, double yaw);
  bool done() const { return index_ >= path_.size(); }
  std::size_t index() const { return index_; }
  std::size_t size() const { return path_.size(); }
  // Horizontal path length of the plan from `start` through every waypoint [m].
  static double length(const Eigen::Vector2d& start, const std::vector<Waypoint>& path);

 private:
  std::vector<Waypoint> path_;
  FollowerConfig c_;
  std::size_t index_ = 0;
  Eigen::Vector2d leg_start_ = Eigen::Vector2d::Zero();
  bool started_ = false;
};

// Plans: an out-and-back to a point at `range` [m] on `bearing` [rad, ENU] and a lawnmower of
// `lanes` lanes of `lane_length` [m] spaced `spacing` [m], both from and back to the origin (the
// hole).
std::vector<Waypoint> outAndBack(double range, double bearing, double depth, double speed);
std::vector<Waypoint> lawnmower(double lane_length, double spacing, int lanes, double bearing,
                                double depth, double speed);

}  // namespace endurance_mission
