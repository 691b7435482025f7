#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace endurance_dock {

struct SpiralParams {
  /// Smallest full field of view of the upward camera (the vertical one for a 4:3 sensor). [rad]
  double camera_fov = 0.8;
  /// Share of the camera footprint seen again by the next arm, against gaps from sway. [0..0.9]
  double overlap = 0.25;
  double min_arm_spacing = 0.3;   // [m] never tighter (close under the ice the footprint is tiny)
  double max_arm_spacing = 10.0;  // [m]
  /// Dead-reckoning error growth per metre travelled (the seed's DR spec is 0.2 %). [0..0.2]
  double drift_fraction = 0.002;
  double drift_sigmas = 3.0;      // [1..10] r_max covers this many sigmas of the drift
  double min_radius = 2.0;        // [m] first spiral's radius never below this
  double restart_growth = 1.5;    // [1..10] r_max grows by this factor on every restart
  double max_radius = 100.0;      // [m] no spiral beyond it
  int max_spirals = 3;            // [1..20] spirals flown before the search aborts
  double waypoint_spacing = 0.5;  // [m] arc length between waypoints

  std::string validate() const;
};

/// Archimedean spiral r = b theta / 2 pi around the expected hole position.
class SpiralPlanner {
 public:
  /// Throws std::invalid_argument when params.validate() fails.
  explicit SpiralPlanner(const SpiralParams& params = SpiralParams());
  const SpiralParams& params() const { return params_; }

  /// Arm spacing b: the width of the ice footprint at range_to_ice, less the overlap, so
  /// successive arms leave no gap on the ice underside. range_to_ice: camera to ice [m].
  double armSpacing(double range_to_ice) const;
  /// Outer radius of spiral number index (0 = first) after travelling distance_travelled [m] on
  /// dead reckoning: drift_sigmas * drift_fraction * distance, at least min_radius, then grown
  /// by restart_growth per restart, capped at max_radius. [m]
  double maxRadius(double distance_travelled, int index) const;
  /// Waypoints (map frame, [m]) from the centre outward to r_max, waypoint_spacing apart.
  std::vector<Eigen::Vector2d> plan(const Eigen::Vector2d& centre, double arm_spacing,
                                    double r_max) const;

 private:
  SpiralParams params_;
};

/// Distance from p to the polyline path. [m]
double distanceToPath(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p);

}  // namespace endurance_dock
