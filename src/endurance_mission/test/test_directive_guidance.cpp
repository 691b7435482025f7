// The executive's directives as setpoints: GOTO steers to the target at depth, ICE_PICK idles the
// vertical thrusters and holds the position where it started, IDLE sends nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "endurance_mission/directive_guidance.h"

using endurance_mission::Directive;
using endurance_mission::DirectiveGuidance;
using endurance_mission::GuidanceConfig;
using endurance_mission::Setpoint;

TEST(DirectiveGuidance, GotoHeadsForTheTargetAtTheTransitDepth) {
  DirectiveGuidance g{GuidanceConfig{}};
  Directive d;
  d.motion = Directive::Motion::GOTO;
  d.target = Eigen::Vector2d(0.0, 100.0);  // due north
  d.depth = 6.0;
  d.speed = 0.4;
  Setpoint sp;
  ASSERT_TRUE(g.update(d, Eigen::Vector2d::Zero(), M_PI / 2, 5.0, &sp));
  EXPECT_EQ(sp.depth_mode, Setpoint::DepthMode::kHold);
  EXPECT_DOUBLE_EQ(sp.depth, 6.0);
  EXPECT_EQ(sp.heading_mode, Setpoint::HeadingMode::kHold);
  EXPECT_NEAR(sp.heading, M_PI / 2, 1e-6);
  EXPECT_NEAR(sp.surge, 0.4, 1e-6);
}

TEST(DirectiveGuidance, IcePickIdlesVerticalAndHoldsWhereItStarted) {
  DirectiveGuidance g{GuidanceConfig{}};
  Directive d;
  d.motion = Directive::Motion::ICE_PICK;
  Setpoint sp;
  ASSERT_TRUE(g.update(d, Eigen::Vector2d(10.0, 0.0), 0.0, 6.0, &sp));
  EXPECT_EQ(sp.depth_mode, Setpoint::DepthMode::kIdle);
  EXPECT_NEAR(sp.surge, 0.0, 1e-9);
  // Drifted 1 m east while rising, facing east: back west = astern.
  ASSERT_TRUE(g.update(d, Eigen::Vector2d(11.0, 0.0), 0.0, 5.0, &sp));
  EXPECT_LT(sp.surge, 0.0);
  EXPECT_NEAR(sp.sway, 0.0, 1e-9);
  EXPECT_LE(std::fabs(sp.surge), GuidanceConfig{}.hold_speed + 1e-12);
  // Facing north the same offset is to starboard... the hold commands port (+y body = west).
  ASSERT_TRUE(g.update(d, Eigen::Vector2d(11.0, 0.0), M_PI / 2, 5.0, &sp));
  EXPECT_GT(sp.sway, 0.0);
  EXPECT_NEAR(sp.heading, 0.0, 1e-9);  // the heading at the start is held
}

TEST(DirectiveGuidance, IdleSendsNothing) {
  DirectiveGuidance g{GuidanceConfig{}};
  Directive d;
  d.motion = Directive::Motion::IDLE;
  Setpoint sp;
  EXPECT_FALSE(g.update(d, Eigen::Vector2d::Zero(), 0.0, 5.0, &sp));
}

TEST(DirectiveGuidance, StopHoldsThePositionAtTheDepthGiven) {
  DirectiveGuidance g{GuidanceConfig{}};
  Directive d;
  d.motion = Directive::Motion::STOP;
  d.target = Eigen::Vector2d(0.0, 0.0);
  d.depth = 5.0;
  Setpoint sp;
  ASSERT_TRUE(g.update(d, Eigen::Vector2d(0.0, -2.0), 0.0, 7.0, &sp));  // 2 m south, facing east
  EXPECT_EQ(sp.depth_mode, Setpoint::DepthMode::kHold);
  EXPECT_DOUBLE_EQ(sp.depth, 5.0);
  EXPECT_GT(sp.sway, 0.0);  // north is to port
}
