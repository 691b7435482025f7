#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "endurance_dock/spiral_planner.h"

using endurance_dock::distanceToPath;
using endurance_dock::SpiralParams;
using endurance_dock::SpiralPlanner;

TEST(SpiralPlanner, ArmSpacingFollowsFootprint) {
  SpiralParams p;
  p.camera_fov = 2.0 * std::atan(0.48);  // 480 rows at f = 500 px
  p.overlap = 0.25;
  const SpiralPlanner planner(p);
  // 4 m below the ice: footprint 2 * 4 * 0.48 = 3.84 m, minus 25 % overlap.
  EXPECT_NEAR(planner.armSpacing(4.0), 3.84 * 0.75, 1e-9);
  // Twice as deep: twice the spacing.
  EXPECT_NEAR(planner.armSpacing(8.0), 2.0 * planner.armSpacing(4.0), 1e-9);
  // Touching the ice: the configured floor.
  EXPECT_NEAR(planner.armSpacing(0.0), p.min_arm_spacing, 1e-12);
}

TEST(SpiralPlanner, RadiusFromDriftAndRestartGrowth) {
  SpiralParams p;
  p.drift_fraction = 0.002;
  p.drift_sigmas = 3.0;
  p.min_radius = 2.0;
  p.restart_growth = 1.5;
  const SpiralPlanner planner(p);
  EXPECT_NEAR(planner.maxRadius(100.0, 0), 2.0, 1e-12);          // floor
  EXPECT_NEAR(planner.maxRadius(2500.0, 0), 15.0, 1e-9);         // 3 * 0.2 % * 2.5 km
  EXPECT_NEAR(planner.maxRadius(2500.0, 2), 15.0 * 2.25, 1e-9);  // two restarts
  EXPECT_NEAR(planner.maxRadius(1e9, 0), p.max_radius, 1e-9);
}

TEST(SpiralPlanner, SpiralIsArchimedeanAndCoversTheDiscWithoutGaps) {
  SpiralParams p;
  p.camera_fov = 0.8;
  const SpiralPlanner planner(p);
  const double range = 3.0;  // [m] camera below the ice
  const double b = planner.armSpacing(range);
  const double footprint = 2.0 * range * std::tan(0.4);  // [m]
  const Eigen::Vector2d centre(12.0, -7.0);
  const double r_max = 8.0;
  const auto path = planner.plan(centre, b, r_max);
  ASSERT_GT(path.size(), 10U);
  // r grows by b per turn.
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_LE((path[i] - path[i - 1]).norm(), p.waypoint_spacing + 1e-9);
  }
  EXPECT_NEAR((path.back() - centre).norm(), r_max, 1e-9);
  // Every point of the disc lies inside the footprint of some part of the path.
  int checked = 0;
  for (double x = -r_max; x <= r_max; x += 0.25) {
    for (double y = -r_max; y <= r_max; y += 0.25) {
      if (std::hypot(x, y) > r_max - 0.5 * b) {
        continue;
      }
      const Eigen::Vector2d q = centre + Eigen::Vector2d(x, y);
      ASSERT_LE(distanceToPath(path, q), 0.5 * footprint) << "gap at " << x << ", " << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 2000);
  // A spiral with arms wider than the footprint leaves gaps: the check above is meaningful.
  const auto sparse = planner.plan(centre, 2.5 * footprint, r_max);
  double worst = 0.0;
  for (double x = -r_max; x <= r_max; x += 0.25) {
    for (double y = -r_max; y <= r_max; y += 0.25) {
      if (std::hypot(x, y) <= r_max - footprint) {
        worst = std::max(worst, distanceToPath(sparse, centre + Eigen::Vector2d(x, y)));
      }
    }
  }
  EXPECT_GT(worst, 0.5 * footprint);
}

TEST(SpiralPlanner, RejectsBadParameters) {
  SpiralParams p;
  p.overlap = 1.5;
  EXPECT_THROW(SpiralPlanner{p}, std::invalid_argument);
  EXPECT_NE(p.validate().find("overlap"), std::string::npos);
  p = SpiralParams();
  p.max_spirals = 0;
  EXPECT_NE(p.validate().find("max_spirals"), std::string::npos);
}
