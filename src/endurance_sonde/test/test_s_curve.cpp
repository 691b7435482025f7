#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "endurance_sonde/s_curve.h"

namespace endurance_sonde {
namespace {
void checkProfile(double start, double goal, const MotionLimits& l) {
  const SCurveProfile p(start, goal, l);
  const double dir = goal >= start ? 1.0 : -1.0;
  const double dt = std::max(1e-4, p.duration() / 4000.0);
  MotionState prev = p.sample(0.0);
  EXPECT_DOUBLE_EQ(prev.position, start);
  for (double t = dt; t <= p.duration() + dt; t += dt) {
    const MotionState s = p.sample(t);
    ASSERT_LE(std::fabs(s.velocity), l.max_velocity * (1 + 1e-9));
    ASSERT_LE(std::fabs(s.acceleration), l.max_acceleration * (1 + 1e-9));
    ASSERT_LE(std::fabs(s.jerk), l.max_jerk * (1 + 1e-9));
    ASSERT_GE(dir * s.velocity, -1e-12);  // never runs backwards
    // Continuity of position and velocity (their rates are bounded).
    ASSERT_LE(std::fabs(s.position - prev.position), l.max_velocity * dt * 1.001 + 1e-12);
    ASSERT_LE(std::fabs(s.velocity - prev.velocity), l.max_acceleration * dt * 1.001 + 1e-12);
    ASSERT_LE(std::fabs(s.acceleration - prev.acceleration), l.max_jerk * dt * 1.001 + 1e-12);
    prev = s;
  }
  // The analytic state just before the end lands on the goal at rest.
  const MotionState end = p.sample(p.duration() - 1e-9);
  EXPECT_NEAR(end.position, goal, 1e-6);
  EXPECT_NEAR(end.velocity, 0.0, 1e-6);
  EXPECT_NEAR(end.acceleration, 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(p.sample(p.duration() + 1.0).position, goal);
}
}  // namespace

TEST(SCurve, LongMoveReachesCruise) {
  const MotionLimits l{0.5, 0.2, 0.5};
  const SCurveProfile p(0.0, 30.0, l);
  EXPECT_TRUE(p.reachesCruise());
  EXPECT_DOUBLE_EQ(p.peakVelocity(), 0.5);
  // t = D/v + v/a + a/j for a trapezoidal-acceleration profile with cruise.
  EXPECT_NEAR(p.duration(), 30.0 / 0.5 + 0.5 / 0.2 + 0.2 / 0.5, 1e-9);
  EXPECT_NEAR(p.sample(p.duration() / 2).velocity, 0.5, 1e-12);
  checkProfile(0.0, 30.0, l);
}

TEST(SCurve, ShortMoveNeverReachesCruise) {
  const MotionLimits l{0.5, 0.2, 0.5};
  // Trapezoidal acceleration but no cruise.
  const SCurveProfile p(2.0, 2.6, l);
  EXPECT_FALSE(p.reachesCruise());
  EXPECT_LT(p.peakVelocity(), 0.5);
  EXPECT_NEAR(2.0 * rampDistance(p.peakVelocity(), l), 0.6, 1e-12);
  checkProfile(2.0, 2.6, l);
  // Very short: triangular acceleration that never reaches the acceleration limit.
  const SCurveProfile q(0.0, 0.01, l);
  EXPECT_FALSE(q.reachesCruise());
  EXPECT_LT(std::sqrt(q.peakVelocity() * l.max_jerk), l.max_acceleration);
  checkProfile(0.0, 0.01, l);
}

TEST(SCurve, NegativeAndZeroMoves) {
  const MotionLimits l{0.4, 0.1, 0.3};
  checkProfile(20.0, 3.0, l);
  const SCurveProfile z(5.0, 5.0, l);
  EXPECT_DOUBLE_EQ(z.duration(), 0.0);
  EXPECT_DOUBLE_EQ(z.sample(1.0).position, 5.0);
}

TEST(SCurve, RandomMovesRespectLimits) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-40.0, 40.0);
  std::uniform_real_distribution<double> lim(0.05, 1.0);
  for (int i = 0; i < 60; ++i)
    checkProfile(pos(rng), pos(rng), MotionLimits{lim(rng), lim(rng), lim(rng)});
}

TEST(SCurve, StopDistanceInverse) {
  const MotionLimits l{1.0, 0.2, 0.5};
  for (double v : {0.01, 0.05, 0.08, 0.1, 0.3, 0.9})
    EXPECT_NEAR(velocityForStopDistance(rampDistance(v, l), l), v, 1e-12);
  EXPECT_DOUBLE_EQ(velocityForStopDistance(0.0, l), 0.0);
  EXPECT_DOUBLE_EQ(velocityForStopDistance(-1.0, l), 0.0);
}

TEST(SCurve, RejectsBadLimits) {
  EXPECT_THROW(SCurveProfile(0, 1, MotionLimits{0.0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(SCurveProfile(0, 1, MotionLimits{1, std::nan(""), 1}), std::invalid_argument);
  EXPECT_THROW(SCurveProfile(0, std::nan(""), MotionLimits{1, 1, 1}), std::invalid_argument);
  EXPECT_NE(validateMotionLimits(MotionLimits{1, 1, -1}).find("max_jerk"), std::string::npos);
}

TEST(JerkLimitedTracker, ReachesTargetWithoutOvershootWithinLimits) {
  const MotionLimits l{0.5, 0.15, 0.3};
  for (double goal : {0.02, 0.3, 1.0, 5.0, 30.0, -4.0}) {
    JerkLimitedTracker tr(l);
    tr.reset(0.0);
    const double dt = 0.05;
    MotionState prev = tr.state();
    double overshoot = 0.0;
    double t = 0.0;
    for (; t < 600.0; t += dt) {
      const MotionState& s = tr.step(goal, 0.4, dt);
      ASSERT_LE(std::fabs(s.velocity), 0.4 * (1.0 + 1e-4));
      ASSERT_LE(std::fabs(s.acceleration), l.max_acceleration + 1e-12);
      ASSERT_LE(std::fabs(s.acceleration - prev.acceleration), l.max_jerk * dt + 1e-9);
      overshoot = std::max(overshoot, (s.position - goal) * (goal > 0 ? 1.0 : -1.0));
      prev = s;
      if (tr.atRest(1e-4, goal)) break;
    }
    EXPECT_TRUE(tr.atRest(1e-4, goal)) << goal;
    EXPECT_LT(overshoot, 1e-4) << goal;
    // About as fast as the planned time-optimal profile.
    const SCurveProfile plan(0.0, goal, MotionLimits{0.4, 0.15, 0.3});
    EXPECT_LT(t, plan.duration() * 1.1 + 0.5) << goal;
  }
}

TEST(JerkLimitedTracker, SpeedLimitDropSlowsSmoothly) {
  const MotionLimits l{0.5, 0.15, 0.3};
  JerkLimitedTracker tr(l);
  tr.reset(0.0);
  const double dt = 0.05;
  for (int i = 0; i < 200; ++i) tr.step(30.0, 0.4, dt);
  EXPECT_NEAR(tr.state().velocity, 0.4, 1e-3);
  MotionState prev = tr.state();
  for (int i = 0; i < 200; ++i) {
    const MotionState& s = tr.step(30.0, 0.1, dt);
    ASSERT_LE(std::fabs(s.acceleration - prev.acceleration), l.max_jerk * dt + 1e-9);
    prev = s;
  }
  EXPECT_NEAR(tr.state().velocity, 0.1, 1e-3);
}

TEST(JerkLimitedTracker, BrakeStopsWithinBrakingDistance) {
  const MotionLimits l{0.5, 0.15, 0.3};
  JerkLimitedTracker tr(l);
  tr.reset(0.0);
  for (int i = 0; i < 100; ++i) tr.step(30.0, 0.4, 0.02);
  const double predicted = tr.brakingDistance();
  const double p0 = tr.state().position;
  for (int i = 0; i < 2000 && std::fabs(tr.state().velocity) > 0.0; ++i) tr.stepBrake(0.02);
  EXPECT_DOUBLE_EQ(tr.state().velocity, 0.0);
  EXPECT_LE(tr.state().position - p0, predicted + 0.01);
  EXPECT_GT(tr.state().position - p0, 0.0);
}

}  // namespace endurance_sonde
