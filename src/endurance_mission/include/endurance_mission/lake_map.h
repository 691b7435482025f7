// What the mission planner and the safety checks know of the lake: the survey map the vehicle
// carries (water depth, where the shore and the glacier face are, where the melt hole is).
// ROS-free.
#pragma once

#include <Eigen/Core>

namespace endurance_mission {

class LakeMap {
 public:
  virtual ~LakeMap() = default;
  /// [m] water depth below the water line at a point of `map` (x, y); 0 on land / off the map.
  virtual double depthAt(const Eigen::Vector2d& p) const = 0;
  /// [m] horizontal distance to the nearest shore (water depth 0); 0 on land.
  virtual double marginDistance(const Eigen::Vector2d& p) const = 0;
  /// [m] horizontal distance to the glacier face; +infinity where the lake has none.
  virtual double glacierDistance(const Eigen::Vector2d& p) const = 0;
  /// [m] the melt hole's centre in `map` (x, y).
  virtual Eigen::Vector2d hole() const = 0;
  /// [m] mean draft of the ice cover below the water line.
  virtual double iceDraft() const = 0;
};

}  // namespace endurance_mission
