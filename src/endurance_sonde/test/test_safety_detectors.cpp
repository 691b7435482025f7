#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "endurance_sonde/profiler.h"
#include "endurance_sonde/safety_detectors.h"

namespace endurance_sonde {

TEST(Persistence, FiresAfterTheDurationAndRestartsOnABreak) {
  Persistence p(0.5);
  EXPECT_FALSE(p.update(0.0, true));
  EXPECT_TRUE(p.running());
  EXPECT_FALSE(p.update(0.4, true));
  EXPECT_FALSE(p.update(0.45, false));  // a break: the clock starts again
  EXPECT_FALSE(p.running());
  EXPECT_FALSE(p.update(0.5, true));
  EXPECT_FALSE(p.update(0.9, true));
  EXPECT_TRUE(p.update(1.0, true));  // held 0.5 s
  EXPECT_FALSE(p.running());         // firing restarts it
  EXPECT_FALSE(p.update(1.25, true));
  EXPECT_TRUE(p.update(1.75, true));
}

TEST(StallDetector, FollowingErrorMustLastTheStallTime) {
  StallDetector d(StallConfig{0.15, 120.0, 0.5});
  const double weight = 30.0;  // [N] a normal tension
  // A short spike of following error (a wave on the drive line) is no stall.
  EXPECT_EQ(d.update(0.0, 0.3, weight), StallCause::NONE);
  EXPECT_EQ(d.update(0.3, 0.3, weight), StallCause::NONE);
  EXPECT_EQ(d.update(0.35, 0.1, weight), StallCause::NONE);
  // At the limit is still following; beyond it for 0.5 s is a stall.
  EXPECT_EQ(d.update(0.4, 0.15, weight), StallCause::NONE);
  EXPECT_EQ(d.update(1.0, 0.16, weight), StallCause::NONE);
  EXPECT_EQ(d.update(1.49, 0.2, weight), StallCause::NONE);
  EXPECT_EQ(d.update(1.5, 0.2, weight), StallCause::FOLLOWING_ERROR);
  EXPECT_EQ(d.update(1.55, 0.2, weight), StallCause::NONE);  // restarted after firing
  d.reset();
  EXPECT_EQ(d.update(1.75, 0.2, weight), StallCause::NONE);
  EXPECT_EQ(d.update(2.25, 0.2, weight), StallCause::FOLLOWING_ERROR);
}

TEST(StallDetector, OverloadIsAStallAndNamedAsSuch) {
  StallDetector d(StallConfig{0.15, 120.0, 0.5});
  EXPECT_EQ(d.update(0.0, 0.0, 150.0), StallCause::NONE);
  EXPECT_EQ(d.update(0.5, 0.0, 150.0), StallCause::OVERLOAD);
  // Both at once: the tension is the cause reported.
  EXPECT_EQ(d.update(1.0, 0.5, 150.0), StallCause::NONE);
  EXPECT_EQ(d.update(1.5, 0.5, 150.0), StallCause::OVERLOAD);
  // The condition changing from overload to following error keeps the stall's clock running.
  EXPECT_EQ(d.update(2.0, 0.0, 150.0), StallCause::NONE);
  EXPECT_EQ(d.update(2.5, 0.5, 30.0), StallCause::FOLLOWING_ERROR);
  EXPECT_STREQ(describe(StallCause::OVERLOAD), "cable tension above the overload limit");
  EXPECT_STREQ(describe(StallCause::FOLLOWING_ERROR), "winch following error above the limit");
}

TEST(SlackDetector, OnlyWhilePayingOutBelowTheCradle) {
  SlackDetector d(SlackConfig{9.0, 1.0, 1.0});
  // Hauling in, or still in the cradle: never slack.
  EXPECT_FALSE(d.update(0.0, false, 5.0, 0.0));
  EXPECT_FALSE(d.update(2.0, false, 5.0, 0.0));
  EXPECT_FALSE(d.update(2.5, true, 0.5, 0.0));
  EXPECT_FALSE(d.update(4.0, true, 0.5, 0.0));
  // Paying out with the sonde's weight on the cable.
  EXPECT_FALSE(d.update(5.0, true, 5.0, 30.0));
  EXPECT_FALSE(d.update(7.0, true, 5.0, 30.0));
  // Slack for 1 s.
  EXPECT_FALSE(d.update(8.0, true, 5.0, 2.0));
  EXPECT_FALSE(d.update(8.9, true, 5.0, 8.9));
  EXPECT_TRUE(d.update(9.0, true, 5.0, 2.0));
  // A tension back at the limit breaks the slack period.
  EXPECT_FALSE(d.update(9.1, true, 5.0, 2.0));
  EXPECT_FALSE(d.update(9.5, true, 5.0, 9.0));
  EXPECT_FALSE(d.update(10.5, true, 5.0, 2.0));
  EXPECT_TRUE(d.update(11.5, true, 5.0, 2.0));
}

TEST(LostEstimateDetector, HoldsThenGivesUpAfterTheTimeout) {
  LostEstimateDetector d(10.0);
  EXPECT_EQ(d.update(0.0, EstimatorState::ALTIMETER_LOCKED), EstimateStatus::USABLE);
  EXPECT_EQ(d.update(1.0, EstimatorState::DEAD_RECKONING_ON_PRIOR), EstimateStatus::USABLE);
  EXPECT_EQ(d.update(2.0, EstimatorState::LOST), EstimateStatus::LOST);
  EXPECT_EQ(d.update(12.0, EstimatorState::UNINITIALIZED), EstimateStatus::LOST);  // 10 s: not yet
  EXPECT_EQ(d.update(12.1, EstimatorState::LOST), EstimateStatus::LOST_TOO_LONG);
  EXPECT_EQ(d.update(12.2, EstimatorState::DEAD_RECKONING_ON_BOTTOM_ESTIMATE),
            EstimateStatus::USABLE);
  EXPECT_EQ(d.update(12.3, EstimatorState::LOST), EstimateStatus::LOST);  // a new period
}

TEST(TensionFilter, FirstValueTakenThenFirstOrderLag) {
  TensionFilter f(0.3);
  EXPECT_DOUBLE_EQ(f.update(30.0, 0.05), 30.0);
  EXPECT_NEAR(f.update(60.0, 0.15), 45.0, 1e-12);  // half of the step in half the filter time
  EXPECT_DOUBLE_EQ(f.update(0.0, 1.0), 0.0);       // a step longer than the filter time: no lag
  f.reset();
  EXPECT_DOUBLE_EQ(f.value(), 0.0);
  EXPECT_DOUBLE_EQ(f.update(12.0, 0.05), 12.0);
  TensionFilter raw(0.0);
  EXPECT_DOUBLE_EQ(raw.update(5.0, 0.05), 5.0);
  EXPECT_DOUBLE_EQ(raw.update(7.0, 0.05), 7.0);
}

TEST(HardPayoutLimit, ClearanceGrowsWithSigmaAndNeverPastTheCable) {
  PayoutLimitConfig c{50.0, 0.4, 3.0};
  HeightEstimate e;
  e.state = EstimatorState::ALTIMETER_LOCKED;
  e.height = 5.0;
  e.height_sigma = 0.01;
  EXPECT_NEAR(hardPayoutLimit(c, e, 10.0), 10.0 + 5.0 - 0.4 - 0.03, 1e-12);
  e.state = EstimatorState::DEAD_RECKONING_ON_PRIOR;
  e.height_sigma = 0.3;
  EXPECT_NEAR(hardPayoutLimit(c, e, 10.0), 10.0 + 5.0 - 0.4 - 0.9, 1e-12);
  e.height = 100.0;
  EXPECT_DOUBLE_EQ(hardPayoutLimit(c, e, 10.0), 50.0);
  // No usable estimate: no further down than now.
  e.state = EstimatorState::LOST;
  EXPECT_DOUBLE_EQ(hardPayoutLimit(c, e, 10.0), 10.0);
  e.state = EstimatorState::UNINITIALIZED;
  EXPECT_DOUBLE_EQ(hardPayoutLimit(c, e, 60.0), 50.0);
}

TEST(SafetyChecks, SpoolerVehicleAndCastTime) {
  SpoolerInput s;
  EXPECT_EQ(spoolerProblem(s), "spooler state invalid");
  s.valid = true;
  EXPECT_EQ(spoolerProblem(s), "");
  s.fault = true;
  EXPECT_EQ(spoolerProblem(s), "spooler reports a fault: winch stopped");

  VehicleInput v;
  v.stamp = 10.0;
  IcePickInput ip;
  ip.stamp = 10.0;
  auto check = [&](double t) { return checkVehicleOnIcePick(v, ip, t, 2.0); };
  EXPECT_EQ(check(10.0).status, VehicleStatus::NO_ICE_PICK);
  EXPECT_EQ(check(10.0).message, "no ice-pick state received");
  ip.valid = true;
  ip.state = "RISING";
  ip.reason = "vertical thrusters idle: floating up";
  EXPECT_EQ(check(10.0).status, VehicleStatus::NOT_SETTLED);
  EXPECT_EQ(check(10.0).message, "RISING (vertical thrusters idle: floating up)");
  EXPECT_TRUE(check(10.0).icePickProblem());
  ip.settled = true;
  ip.state = "SETTLED";
  ip.reason = "";
  EXPECT_EQ(check(10.0).status, VehicleStatus::NO_DEPTH);  // settled, but no vehicle depth
  EXPECT_EQ(check(10.0).message, "no valid vehicle depth");
  EXPECT_FALSE(check(10.0).icePickProblem());
  v.valid = true;
  EXPECT_TRUE(check(12.0).ok());  // the timeout is inclusive
  EXPECT_EQ(check(12.0).message, "SETTLED");
  EXPECT_EQ(check(12.01).status, VehicleStatus::ICE_PICK_STALE);
  EXPECT_EQ(check(12.5).message, "ice-pick state 2.5 s old (timeout 2 s): last SETTLED");
  EXPECT_TRUE(check(12.5).icePickProblem());
  ip.stamp = 11.0;  // a fresh ice-pick state, the vehicle depth stale
  EXPECT_EQ(check(12.5).status, VehicleStatus::DEPTH_STALE);
  EXPECT_EQ(check(12.5).message, "vehicle depth 2.5 s old (timeout 2 s)");
  ip.state = "";
  ip.settled = false;
  EXPECT_EQ(describeIcePick(ip), "(unnamed state)");

  EXPECT_FALSE(castTimeExceeded(3600.0, 0.0, 3600.0));
  EXPECT_TRUE(castTimeExceeded(3600.5, 0.0, 3600.0));
}

}  // namespace endurance_sonde
