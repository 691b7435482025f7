#include <gtest/gtest.h>

#include <cmath>

#include "endurance_dock/controllers.h"

using endurance_dock::angleErrorInBase;
using endurance_dock::LateralParams;
using endurance_dock::LateralPd;
using endurance_dock::VerticalParams;
using endurance_dock::VerticalPid;

TEST(Controllers, ImageToBaseConvention) {
  // Light toward -v (image top) is ahead of the vehicle, +u is to its left (upward camera).
  const Eigen::Vector2d ahead = angleErrorInBase(0.0, -0.1, 0.0);
  EXPECT_NEAR(ahead.x(), 0.1, 1e-12);
  EXPECT_NEAR(ahead.y(), 0.0, 1e-12);
  const Eigen::Vector2d left = angleErrorInBase(0.1, 0.0, 0.0);
  EXPECT_NEAR(left.x(), 0.0, 1e-12);
  EXPECT_NEAR(left.y(), 0.1, 1e-12);
  // Camera turned 90 deg CCW: the image top now points to base_link +y.
  const Eigen::Vector2d turned = angleErrorInBase(0.0, -0.1, M_PI / 2.0);
  EXPECT_NEAR(turned.x(), 0.0, 1e-12);
  EXPECT_NEAR(turned.y(), 0.1, 1e-12);
}

TEST(Controllers, LateralPdSteersTowardTheLight) {
  LateralParams p;
  p.kp = 1.0;
  p.kd = 0.5;
  p.max_speed = 1.0;
  LateralPd pd(p);
  // Light ahead-left: surge > 0, sway > 0.
  Eigen::Vector2d v = pd.update(0.05, -0.08, 0.0);
  EXPECT_NEAR(v.x(), 0.08, 1e-12);  // no derivative on the first sample
  EXPECT_NEAR(v.y(), 0.05, 1e-12);
  // Error shrinking: the derivative brakes.
  v = pd.update(0.05, -0.04, 0.5);
  EXPECT_NEAR(v.x(), 0.04 + 0.5 * (0.04 - 0.08) / 0.5, 1e-12);
  // Saturation.
  v = pd.update(2.0, 2.0, 0.6);
  EXPECT_LE(std::fabs(v.x()), p.max_speed + 1e-12);
  EXPECT_LE(std::fabs(v.y()), p.max_speed + 1e-12);
  EXPECT_LT(v.x(), 0.0);
  EXPECT_GT(v.y(), 0.0);
}

TEST(Controllers, VerticalPidOnlyWhileCentred) {
  VerticalParams p;
  p.kp = 0.5;
  p.ki = 0.1;
  p.kd = 0.0;
  p.max_speed = 5.0;
  VerticalPid pid(p);
  EXPECT_TRUE(VerticalPid::isCentred(0.01, 0.01, 0.035));
  EXPECT_FALSE(VerticalPid::isCentred(0.03, 0.03, 0.035));
  // Too deep by 2 m: rise (positive heave, world up).
  EXPECT_NEAR(pid.update(5.0, 3.0, true, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(pid.update(5.0, 3.0, true, 1.0), 1.0 + 0.1 * 2.0, 1e-12);
  // Off centre: no vertical command, the integral is frozen.
  EXPECT_EQ(pid.update(5.0, 3.0, false, 2.0), 0.0);
  EXPECT_NEAR(pid.update(5.0, 3.0, true, 3.0), 1.0 + 0.1 * 2.0, 1e-12);
  // Above the target: sink.
  EXPECT_LT(pid.update(2.0, 3.0, true, 4.0), 0.0);
}

TEST(Controllers, RejectBadParameters) {
  LateralParams lp;
  lp.max_speed = -1.0;
  EXPECT_NE(lp.validate().find("max_speed"), std::string::npos);
  EXPECT_THROW(LateralPd{lp}, std::invalid_argument);
  VerticalParams vp;
  vp.centre_gate = 0.0;
  EXPECT_NE(vp.validate().find("centre_gate"), std::string::npos);
}
