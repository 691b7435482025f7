// Waypoint guidance on a kinematic unicycle: the vehicle reaches every waypoint of an out-and-back
// and a lawnmower plan, in order, and stays near the legs.
#include <gtest/gtest.h>

#include <cmath>

#include "endurance_mission/waypoint_follower.h"

using endurance_mission::FollowerConfig;
using endurance_mission::Waypoint;
using endurance_mission::WaypointFollower;

namespace {
// Simulates a vehicle that turns at most 0.2 rad/s toward the commanded heading and moves at the
// commanded surge; returns the max cross-track distance from the plan's legs.
double fly(WaypointFollower& f, const std::vector<Waypoint>& plan, double max_time, double* t_out) {
  Eigen::Vector2d p(0, 0);
  double yaw = 1.0, t = 0.0, worst = 0.0;
  const double dt = 0.1;
  Eigen::Vector2d prev(0, 0);
  std::size_t leg = 0;
  while (!f.done() && t < max_time) {
    auto sp = f.update(p, yaw);
    const double err = endurance_mission::wrapAngle(sp.heading - yaw);
    yaw += std::clamp(err, -0.2 * dt, 0.2 * dt);
    p += sp.surge * dt * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
    t += dt;
    if (f.index() != leg) {
      prev = Eigen::Vector2d(plan[leg].x, plan[leg].y);
      leg = f.index();
    }
    if (leg < plan.size() && leg > 0) {
      const Eigen::Vector2d a = prev, b(plan[leg].x, plan[leg].y);
      const Eigen::Vector2d d = (b - a).normalized();
      const Eigen::Vector2d r = p - a;
      worst = std::max(worst, std::abs(d.x() * r.y() - d.y() * r.x()));
    }
  }
  *t_out = t;
  return worst;
}
}  // namespace

TEST(WaypointFollower, OutAndBackReturnsToTheHole) {
  const auto plan = endurance_mission::outAndBack(200.0, 0.3, 5.0, 0.4);
  WaypointFollower f(plan, FollowerConfig{});
  double t = 0.0;
  const double xtrack = fly(f, plan, 5000.0, &t);
  EXPECT_TRUE(f.done());
  EXPECT_LT(t, 2 * 200.0 / 0.4 + 200.0);
  EXPECT_LT(xtrack, 3.0);
  EXPECT_NEAR(WaypointFollower::length({0, 0}, plan), 400.0, 1e-9);
}

TEST(WaypointFollower, LawnmowerVisitsEveryLane) {
  const auto plan = endurance_mission::lawnmower(100.0, 20.0, 4, 0.0, 6.0, 0.4);
  ASSERT_EQ(plan.size(), 9u);
  WaypointFollower f(plan, FollowerConfig{});
  double t = 0.0;
  const double xtrack = fly(f, plan, 10000.0, &t);
  EXPECT_TRUE(f.done());
  EXPECT_EQ(f.index(), plan.size());
  EXPECT_LT(xtrack, 12.0);  // the 20 m lane change with a 0.2 rad/s turn overshoots a little
}

TEST(WaypointFollower, HoldsDepthOfTheLeg) {
  std::vector<Waypoint> plan{{50.0, 0.0, 7.5, 0.3}};
  WaypointFollower f(plan, FollowerConfig{});
  const auto sp = f.update({0.0, 0.0}, 0.0);
  EXPECT_EQ(sp.depth_mode, endurance_mission::Setpoint::DepthMode::kHold);
  EXPECT_DOUBLE_EQ(sp.depth, 7.5);
  EXPECT_NEAR(sp.heading, 0.0, 1e-9);
  EXPECT_NEAR(sp.surge, 0.3, 1e-9);
}

TEST(WaypointFollower, RejectsBadPlansNamingTheField) {
  std::vector<Waypoint> plan{{10.0, 0.0, 5.0, 0.3}, {0.0, 0.0, 80.0, 0.3}};
  try {
    WaypointFollower f(plan, FollowerConfig{});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("waypoints[1].depth"), std::string::npos) << e.what();
  }
  plan[1].depth = 5.0;
  plan[0].speed = std::nan("");
  EXPECT_THROW(WaypointFollower(plan, FollowerConfig{}), std::invalid_argument);
  EXPECT_THROW(WaypointFollower({}, FollowerConfig{}), std::invalid_argument);
}
