#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "endurance_sonde/spool_kinematics.h"

namespace endurance_sonde {
namespace {
SpoolGeometry geometry() {
  SpoolGeometry g;
  g.drum_radius = 0.05;
  g.cable_diameter = 0.004;
  g.layer_pitch = 0.004;
  g.drum_width = 0.1;
  g.cable_length = 50.0;
  g.counts_per_rev = 4096;
  g.gear_ratio = 20;
  return g;
}
}  // namespace

TEST(SpoolKinematics, LayerGeometry) {
  const SpoolKinematics k(geometry());
  EXPECT_EQ(k.turnsPerLayer(), 25);
  EXPECT_DOUBLE_EQ(k.layerRadius(0), 0.052);
  EXPECT_DOUBLE_EQ(k.layerRadius(3), 0.064);
  // One full layer 0 = 25 turns of circumference 2 pi 0.052.
  EXPECT_NEAR(k.woundLengthFromTurns(25.0), 25 * 2 * M_PI * 0.052, 1e-12);
  EXPECT_NEAR(k.woundLengthFromTurns(26.0), 25 * 2 * M_PI * 0.052 + 2 * M_PI * 0.056, 1e-12);
}

TEST(SpoolKinematics, StowedIsZeroBothWays) {
  const SpoolKinematics k(geometry());
  EXPECT_NEAR(k.payoutFromCounts(0.0), 0.0, 1e-12);
  EXPECT_NEAR(k.countsFromPayout(0.0), 0.0, 1e-6);
  EXPECT_EQ(k.countsFromPayoutRounded(0.0), 0);
}

TEST(SpoolKinematics, EffectiveRadiusShrinksAsCablePaysOut) {
  const SpoolKinematics k(geometry());
  // 50 m: layers of 8.17, 8.80, 9.42, 10.05, 10.68 m (sum 47.12) + part of layer 5.
  EXPECT_EQ(k.layerAtPayout(0.0), 5);
  EXPECT_EQ(k.layerAtPayout(49.9), 0);
  double last = 1e9;
  for (double p = 0.0; p < 50.0; p += 0.5) {
    const double r = k.effectiveRadius(p);
    EXPECT_LE(r, last + 1e-15);
    last = r;
  }
  // The outer layer pays out more cable per drum turn than the core layer.
  const double per_rev = k.countsPerDrumRev();
  const double near_stowed = k.payoutFromCounts(per_rev) - k.payoutFromCounts(0.0);
  const double near_end = k.payoutFromCounts(k.countsFromPayout(49.0) + per_rev) - 49.0;
  EXPECT_NEAR(near_stowed, 2 * M_PI * k.layerRadius(5), 1e-9);
  EXPECT_NEAR(near_end, 2 * M_PI * k.layerRadius(0), 1e-9);
  EXPECT_GT(near_stowed, near_end);
}

TEST(SpoolKinematics, PayoutCountsRoundTripExact) {
  const SpoolKinematics k(geometry());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> payout(-1.0, 55.0);
  for (int i = 0; i < 20000; ++i) {
    const double p = payout(rng);
    EXPECT_NEAR(k.payoutFromCounts(k.countsFromPayout(p)), p, 1e-9) << p;
  }
  // Integer counts survive the trip through metres (one count is ~4 um of cable).
  std::uniform_int_distribution<int64_t> counts(-100000, 6000000);
  for (int i = 0; i < 20000; ++i) {
    const int64_t c = counts(rng);
    EXPECT_EQ(k.countsFromPayoutRounded(k.payoutFromCounts(static_cast<double>(c))), c);
  }
}

TEST(SpoolKinematics, MonotonicAcrossLayerBoundaries) {
  const SpoolKinematics k(geometry());
  double last = -1e9;
  for (double c = -1000.0; c < 5.5e6; c += 997.0) {
    const double p = k.payoutFromCounts(c);
    EXPECT_GT(p, last);
    last = p;
  }
}

TEST(SpoolKinematics, RatesFollowTheLayer) {
  const SpoolKinematics k(geometry());
  const double rate = 204800.0;  // 3000 rpm motor
  // 150 drum rpm = 2.5 rev/s -> 2.5 * 2 pi r.
  EXPECT_NEAR(k.payoutRateFromCountRate(rate, 0.0), 2.5 * 2 * M_PI * k.layerRadius(5), 1e-9);
  EXPECT_NEAR(k.payoutRateFromCountRate(rate, 49.0), 2.5 * 2 * M_PI * k.layerRadius(0), 1e-9);
  for (double p : {0.0, 10.0, 30.0, 49.0})
    EXPECT_NEAR(k.countRateFromPayoutRate(k.payoutRateFromCountRate(1234.5, p), p), 1234.5, 1e-9);
  EXPECT_LT(k.cableSpeedLimit(rate, 49.0), k.cableSpeedLimit(rate, 0.0));
}

TEST(SpoolKinematics, RejectsBadGeometryNamingTheField) {
  SpoolGeometry g = geometry();
  g.drum_radius = std::nan("");
  EXPECT_NE(validateSpoolGeometry(g).find("drum_radius"), std::string::npos);
  g = geometry();
  g.cable_diameter = -0.004;
  EXPECT_NE(validateSpoolGeometry(g).find("cable_diameter"), std::string::npos);
  g = geometry();
  g.counts_per_rev = 0.0;
  EXPECT_THROW(SpoolKinematics{g}, std::invalid_argument);
  EXPECT_TRUE(validateSpoolGeometry(geometry()).empty());
}

}  // namespace endurance_sonde
