#pragma once

// A kinematic vehicle under the ice, shared by the state-machine tests and bench_dock: the light
// hangs above a shaft through the ice and is seen only through the shaft and within the camera's
// field of view. Its "tracker" identifies the light once it has been in view for 2 s (the
// acquisition requirement) and keeps it while in view; camera noise is added to the angles.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <random>

#include "endurance_dock/docking_state_machine.h"

namespace endurance_dock {
namespace kinematic {

struct World {
  Eigen::Vector2d hole{0.0, 0.0};
  double hole_radius = 1.0;   // [m]
  double ice_depth = 3.5;     // [m]
  double light_depth = -0.5;  // [m]
  double half_fov = 0.4;      // [rad]
  Eigen::Vector2d p{0.0, 0.0};
  double depth = 6.0;
  double yaw = 0.3;
  double t = 0.0;
  double in_view_since = -1.0;
  double max_offset_in_hole = 0.0;    // [m] from the shaft axis while inside the ice
  double min_depth = 1e9;             // [m]
  double angle_noise = 0.0;           // [rad] 1-sigma noise on the measured angles
  Eigen::Vector2d current{0.0, 0.0};  // [m/s] map-frame water current pushing the vehicle
  double sum_sq_rise = 0.0;           // [m^2] squared offsets while rising
  int n_rise = 0;
  std::mt19937 rng{1};

  endurance_dock::DockInput sense() {
    endurance_dock::DockInput in;
    in.stamp = t;
    in.position = p;
    in.yaw = yaw;
    in.depth = depth;
    const Eigen::Vector2d rel_map = hole - p;
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Eigen::Vector2d rel(c * rel_map.x() + s * rel_map.y(),
                              -s * rel_map.x() + c * rel_map.y());
    const double h = depth - light_depth;
    const double tx = std::atan(rel.y() / h);   // optical x = base y
    const double ty = std::atan(-rel.x() / h);  // optical y = -base x
    // Where the line of sight crosses the ice underside, relative to the shaft axis.
    const double k = depth > ice_depth ? (ice_depth - light_depth) / h : 1.0;
    const bool through_shaft = rel_map.norm() * k < hole_radius;
    const bool in_view =
        h > 0.0 && through_shaft && std::fabs(tx) < half_fov && std::fabs(ty) < 0.75 * half_fov;
    if (!in_view) {
      in_view_since = -1.0;
    } else if (in_view_since < 0.0) {
      in_view_since = t;
    }
    in.light_found = in_view && t - in_view_since >= 2.0;
    std::normal_distribution<double> noise(0.0, angle_noise > 0.0 ? angle_noise : 1e-12);
    in.theta_x = tx + (angle_noise > 0.0 ? noise(rng) : 0.0);
    in.theta_y = ty + (angle_noise > 0.0 ? noise(rng) : 0.0);
    return in;
  }

  void apply(const endurance_dock::DockCommand& cmd, double dt) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    p += dt *
         (Eigen::Vector2d(c * cmd.surge - s * cmd.sway, s * cmd.surge + c * cmd.sway) + current);
    if (cmd.vertical == endurance_dock::DockCommand::Vertical::kVelocity && cmd.heave > 0.0) {
      sum_sq_rise += (p - hole).squaredNorm();
      ++n_rise;
    }
    switch (cmd.vertical) {
      case endurance_dock::DockCommand::Vertical::kVelocity:
        depth -= cmd.heave * dt;
        break;
      case endurance_dock::DockCommand::Vertical::kHold:
        depth += (cmd.hold_depth - depth) * std::min(1.0, dt / 2.0);
        break;
      case endurance_dock::DockCommand::Vertical::kIdle:
        depth += 0.1 * dt;  // sinking on the descent weight
        break;
    }
    t += dt;
    if (depth < ice_depth) {
      max_offset_in_hole = std::max(max_offset_in_hole, (p - hole).norm());
    }
    min_depth = std::min(min_depth, depth);
  }
};

}  // namespace kinematic
}  // namespace endurance_dock
