// USBL aiding, step 1 and 4 of docs/usbl_aiding.md: the geometry of a fix and the geometry mask
// (no-trust polygons, reflector segments).
#include "endurance_nav/usbl_aiding.h"

#include <boost/geometry/algorithms/covered_by.hpp>
#include <boost/geometry/algorithms/distance.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/ring.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/strategies/strategies.hpp>

#include <cmath>
#include <vector>

namespace endurance_nav {
namespace {

namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
// Open (the first vertex is not repeated); the winding does not matter for covered_by.
using Ring = bg::model::ring<Point, true, false>;
using Segment = bg::model::segment<Point>;

Point toPoint(const Eigen::Vector2d& v) { return Point(v.x(), v.y()); }

/// Inside or on the boundary of the polygon.
bool pointInPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  Ring ring;
  for (const Eigen::Vector2d& v : polygon) ring.push_back(toPoint(v));
  return bg::covered_by(toPoint(p), ring);
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  return bg::distance(toPoint(p), Segment(toPoint(a), toPoint(b)));
}

}  // namespace

FixGeometry computeFixGeometry(const UsblConfig& config, const UsblFix& fix,
                               const Eigen::Quaterniond& attitude, double vehicle_z,
                               const Eigen::Vector3d& transponder) {
  FixGeometry g;
  if (!fix.relative_position.allFinite() || !std::isfinite(fix.range) ||
      !std::isfinite(vehicle_z) || !attitude.coeffs().allFinite() || !transponder.allFinite()) {
    return g;
  }
  const double range = fix.range > 0.0 ? fix.range : fix.relative_position.norm();
  if (range < config.min_range || range > config.max_range) return g;
  g.range = range;
  g.sigma = config.sigma_constant + config.sigma_per_range * range;
  const Eigen::Vector3d d = attitude * (config.mounting * fix.relative_position);
  const Eigen::Vector3d arm = attitude * config.lever_arm;
  const double dz = transponder.z() - (vehicle_z + arm.z());
  // A slant range shorter than the known depth difference (beyond the range noise) is impossible.
  if (range < std::abs(dz) - 3.0 * g.sigma) return g;
  // The horizontal part is used as measured, not rescaled to sqrt(r^2 - dz^2) from the slant
  // range and the known depth difference: a vertical error e enters that length as
  // ~(dz e + e^2 / 2) / h, biased outwards by e^2 / 2h near the transponder (a metre at the hole
  // with the waveguide's ~3 m), while an elevation error moves d_xy only by ~|dz| times the angle
  // error.
  const Eigen::Vector2d dxy = d.head<2>();
  g.vehicle_xy = transponder.head<2>() - dxy - arm.head<2>();
  g.bearing = std::atan2(-dxy.y(), -dxy.x());
  g.valid = g.vehicle_xy.allFinite();
  return g;
}

bool UsblAiding::inMask(const Eigen::Vector2d& xy) const {
  for (const auto& zone : config_.no_trust_zones) {
    if (pointInPolygon(xy, zone.vertices)) return true;
  }
  for (const auto& r : config_.reflectors) {
    if (distanceToSegment(xy, r.a, r.b) < r.clearance) return true;
  }
  return false;
}

}  // namespace endurance_nav
