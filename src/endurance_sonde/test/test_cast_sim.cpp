#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "endurance_sonde/cast_runner.h"

namespace endurance_sonde {
namespace {
ProfilerConfig profilerConfig() {
  ProfilerConfig c;
  c.estimator.altimeter_offset = 0.3;  // the altimeter face sits 0.3 m below the pressure port
  return c;
}
}  // namespace

TEST(CastSimulation, RandomCastsNoContactFinalHeightAllBins) {
  std::mt19937 rng(2024);
  for (int i = 0; i < 5; ++i) {
    const CastScenario sc = randomScenario(rng);
    const CastReport r = runCast(sc, profilerConfig());
    EXPECT_EQ(r.outcome, Outcome::SUCCEEDED) << i;
    EXPECT_FALSE(r.bottom_contact) << i;
    EXPECT_GT(r.min_true_height, 0.5) << i;
    ASSERT_TRUE(r.turned_around) << i;
    EXPECT_NEAR(r.true_height_at_turn, 1.0, 0.1) << i << " water column " << r.water_column;
    EXPECT_GE(r.bins_filled, 0.99) << i;
    EXPECT_NEAR(r.final_payout, 0.0, 0.05) << i;
    EXPECT_EQ(r.images, 11u) << i;
    // ~30 % of the altimeter readings were missing, as configured.
    EXPECT_GT(r.altimeter_miss_fraction, 0.15) << i;
  }
}

TEST(CastSimulation, DeadAltimeterStopsHigherOnThePriorWithoutContact) {
  std::mt19937 rng(7);
  CastScenario sc = randomScenario(rng, 15.0, 20.0);
  sc.plant.altimeter_dead = true;
  sc.prior_sigma = 0.25;
  const CastReport r = runCast(sc, profilerConfig());
  EXPECT_EQ(r.outcome, Outcome::SUCCEEDED);
  EXPECT_FALSE(r.bottom_contact);
  ASSERT_TRUE(r.turned_around);
  // Stop height 0.4 + 3 sigma ~ 1.2 m on the estimate; the truth is within the prior's error.
  EXPECT_GT(r.estimated_height_at_turn, 1.1);
  EXPECT_GT(r.true_height_at_turn, 0.4);
}

TEST(CastSimulation, SoftBottomLocksLateStillStopsAtOneMetre) {
  std::mt19937 rng(5);
  CastScenario sc = randomScenario(rng, 30.0, 35.0);
  sc.plant.soft_bottom_range = 6.0;  // almost no echo until 6 m above the floor
  const CastReport r = runCast(sc, profilerConfig());
  EXPECT_EQ(r.outcome, Outcome::SUCCEEDED);
  EXPECT_FALSE(r.bottom_contact);
  ASSERT_TRUE(r.turned_around);
  EXPECT_NEAR(r.true_height_at_turn, 1.0, 0.1);
  EXPECT_GT(r.altimeter_miss_fraction, 0.6);
}

TEST(CastSimulation, PreemptMidCastRetracts) {
  std::mt19937 rng(11);
  CastScenario sc = randomScenario(rng, 25.0, 30.0);
  sc.preempt_at = 40.0;  // on the way down
  const CastReport r = runCast(sc, profilerConfig());
  EXPECT_EQ(r.outcome, Outcome::PREEMPTED);
  EXPECT_FALSE(r.turned_around);
  EXPECT_NEAR(r.final_payout, 0.0, 0.05);
  EXPECT_LT(r.max_payout, 0.25 * 40.0);
}

}  // namespace endurance_sonde
