#include "endurance_dock/spiral_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace endurance_dock {

std::string SpiralParams::validate() const {
  std::ostringstream os;
  if (!(camera_fov > 0.01) || !(camera_fov < 3.0)) {
    os << "camera_fov = " << camera_fov << " rad is outside (0.01, 3.0)";
  } else if (!(overlap >= 0.0) || !(overlap <= 0.9)) {
    os << "overlap = " << overlap << " is outside [0, 0.9]";
  } else if (!(min_arm_spacing > 0.0) || !(min_arm_spacing <= max_arm_spacing)) {
    os << "min_arm_spacing = " << min_arm_spacing << " m is outside (0, max_arm_spacing]";
  } else if (!(max_arm_spacing <= 100.0)) {
    os << "max_arm_spacing = " << max_arm_spacing << " m is outside [min_arm_spacing, 100]";
  } else if (!(drift_fraction >= 0.0) || !(drift_fraction <= 0.2)) {
    os << "drift_fraction = " << drift_fraction << " is outside [0, 0.2]";
  } else if (!(drift_sigmas >= 1.0) || !(drift_sigmas <= 10.0)) {
    os << "drift_sigmas = " << drift_sigmas << " is outside [1, 10]";
  } else if (!(min_radius > 0.0) || !(min_radius <= max_radius)) {
    os << "min_radius = " << min_radius << " m is outside (0, max_radius]";
  } else if (!(max_radius <= 1000.0)) {
    os << "max_radius = " << max_radius << " m is outside [min_radius, 1000]";
  } else if (!(restart_growth >= 1.0) || !(restart_growth <= 10.0)) {
    os << "restart_growth = " << restart_growth << " is outside [1, 10]";
  } else if (max_spirals < 1 || max_spirals > 20) {
    os << "max_spirals = " << max_spirals << " is outside [1, 20]";
  } else if (!(waypoint_spacing >= 0.05) || !(waypoint_spacing <= 10.0)) {
    os << "waypoint_spacing = " << waypoint_spacing << " m is outside [0.05, 10]";
  }
  return os.str();
}

SpiralPlanner::SpiralPlanner(const SpiralParams& params) : params_(params) {
  const std::string error = params.validate();
  if (!error.empty()) {
    throw std::invalid_argument(error);
  }
}

double SpiralPlanner::armSpacing(double range_to_ice) const {
  const double range = std::isfinite(range_to_ice) ? std::max(0.0, range_to_ice) : 0.0;
  const double footprint = 2.0 * range * std::tan(0.5 * params_.camera_fov);  // [m] on the ice
  const double b = footprint * (1.0 - params_.overlap);
  return std::clamp(b, params_.min_arm_spacing, params_.max_arm_spacing);
}

double SpiralPlanner::maxRadius(double distance_travelled, int index) const {
  const double d = std::isfinite(distance_travelled) ? std::max(0.0, distance_travelled) : 0.0;
  double r = std::max(params_.min_radius, params_.drift_sigmas * params_.drift_fraction * d);
  r *= std::pow(params_.restart_growth, std::max(0, index));
  return std::min(r, params_.max_radius);
}

std::vector<Eigen::Vector2d> SpiralPlanner::plan(const Eigen::Vector2d& centre, double arm_spacing,
                                                 double r_max) const {
  std::vector<Eigen::Vector2d> path;
  const double b = std::clamp(arm_spacing, params_.min_arm_spacing, params_.max_arm_spacing);
  const double rm = std::clamp(r_max, 0.0, params_.max_radius);
  const double k = b / (2.0 * M_PI);  // r = k theta
  const double theta_max = rm / k;
  const double ds = params_.waypoint_spacing;
  path.push_back(centre);
  double theta = 0.0;
  while (theta < theta_max) {
    // ds = sqrt(r^2 + k^2) dtheta along an Archimedean spiral.
    // Step with the radius at the far end, so the arc (and the chord) stays within ds.
    const double r0 = k * theta;
    const double r1 = k * (theta + ds / std::sqrt(r0 * r0 + k * k));
    theta = std::min(theta_max, theta + ds / std::sqrt(r1 * r1 + k * k));
    const double rr = k * theta;
    path.emplace_back(centre.x() + rr * std::cos(theta), centre.y() + rr * std::sin(theta));
  }
  return path;
}

double distanceToPath(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p) {
  if (path.empty()) {
    return std::numeric_limits<double>::infinity();
  }
  double best = (path.front() - p).norm();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d a = path[i - 1];
    const Eigen::Vector2d ab = path[i] - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + s * ab - p).norm());
  }
  return best;
}

}  // namespace endurance_dock
