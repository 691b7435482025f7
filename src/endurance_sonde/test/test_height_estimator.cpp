#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "endurance_sonde/height_estimator.h"

namespace endurance_sonde {
namespace {
// A sonde lowered at constant speed under a vehicle ice-picked at 4 m, over a flat bottom; every
// sensor is sampled at 10 Hz with realistic noise. The altimeter can be switched off by a
// predicate (dropouts) and can emit spurious returns.
struct Scenario {
  double bottom = 25.0;        // [m] true bottom depth
  double spooler_depth = 4.3;  // [m]
  double speed = 0.25;         // [m/s] descent
  double stop_height = 1.0;    // [m] the sonde stops here
  double prior = 25.3;         // [m] DVL prior
  double prior_sigma = 0.5;    // [m]
  double spurious_rate = 0.0;  // [-] probability of a spurious short return
  unsigned seed = 1;
};

struct Trace {
  double max_abs_error = 0.0;  // [m] height error over the run, after the first lock
  double final_error = 0.0;    // [m]
  EstimatorState final_state = EstimatorState::UNINITIALIZED;
  double final_sigma = 0.0;
  int max_consecutive_bad = 0;  // error > 3 sigma + 1 cm, consecutive steps
  HeightEstimate last;
};

template <typename Dropout>
Trace run(const Scenario& sc, double duration, Dropout dropout,
          HeightEstimator* est_out = nullptr) {
  std::mt19937 rng(sc.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  HeightEstimator est;
  est.setBottomPrior(0.0, sc.prior, sc.prior_sigma, BottomSource::DVL_ALTITUDE);
  Trace tr;
  int bad = 0;
  bool seen_lock = false;
  const double stop_payout = sc.bottom - sc.spooler_depth - sc.stop_height;
  const double payout_scale = 0.99;  // cable angle: the sonde is 1 % shallower than the payout
  for (int k = 0; k * 0.1 <= duration; ++k) {
    const double t = k * 0.1;
    const double payout = std::min(stop_payout / payout_scale, sc.speed * t);
    const double z = sc.spooler_depth + payout * payout_scale;
    est.updatePayout(t, payout, sc.spooler_depth);
    est.updatePressure(t, z + 0.01 * n01(rng));
    const double range = sc.bottom - z;
    if (!dropout(t, rng)) {
      if (u01(rng) < sc.spurious_rate)
        est.updateAltimeter(t, range * u01(rng));
      else
        est.updateAltimeter(t, range + 0.01 * n01(rng));
    } else {
      est.updateAltimeter(t, 0.0, false);
    }
    const HeightEstimate e = est.estimate(t);
    if (e.state == EstimatorState::ALTIMETER_LOCKED) seen_lock = true;
    if (seen_lock) {
      const double err = e.height - range;
      tr.max_abs_error = std::max(tr.max_abs_error, std::fabs(err));
      bad = std::fabs(err) > 3.0 * e.height_sigma + 0.01 ? bad + 1 : 0;
      tr.max_consecutive_bad = std::max(tr.max_consecutive_bad, bad);
    }
    tr.final_error = e.height - range;
    tr.final_state = e.state;
    tr.final_sigma = e.height_sigma;
    tr.last = e;
  }
  if (est_out) *est_out = est;
  return tr;
}

auto noDropout = [](double, std::mt19937&) { return false; };
}  // namespace

TEST(HeightEstimator, UninitializedWithoutDepthLostWithoutBottom) {
  HeightEstimator est;
  EXPECT_EQ(est.estimate(0.0).state, EstimatorState::UNINITIALIZED);
  EXPECT_EQ(est.updateAltimeter(0.0, 10.0), AltimeterVerdict::NOT_READY);
  est.updatePressure(0.1, 4.0);
  EXPECT_EQ(est.estimate(0.1).state, EstimatorState::LOST);  // no bottom at all yet
  est.setBottomPrior(0.2, 30.0, 0.3, BottomSource::KNOWN_DEPTH);
  const HeightEstimate e = est.estimate(0.2);
  EXPECT_EQ(e.state, EstimatorState::DEAD_RECKONING_ON_PRIOR);
  EXPECT_NEAR(e.height, 26.0, 1e-9);
  EXPECT_NEAR(e.height_sigma, std::hypot(0.3, 0.02), 1e-3);
}

TEST(HeightEstimator, LocksAndTracksWithCleanAltimeter) {
  Scenario sc;
  const Trace tr = run(sc, 120.0, noDropout);
  EXPECT_EQ(tr.final_state, EstimatorState::ALTIMETER_LOCKED);
  EXPECT_LT(std::fabs(tr.final_error), 0.02);
  EXPECT_LT(tr.final_sigma, 0.03);
  EXPECT_LT(tr.max_abs_error, 0.35);  // the DVL prior is 0.3 m off until the first return
  EXPECT_EQ(tr.last.bottom_source, BottomSource::ALTIMETER);
  EXPECT_NEAR(tr.last.bottom_depth, sc.bottom, 0.03);
}

TEST(HeightEstimator, FiveSecondDropoutCoastsOnTheBottomEstimate) {
  Scenario sc;
  // The sonde is still descending at 0.25 m/s through a 5 s dropout near the bottom.
  HeightEstimator est;
  const Trace tr = run(
      sc, 79.95, [](double t, std::mt19937&) { return t >= 75.0 && t < 80.0; }, &est);
  EXPECT_EQ(tr.final_state, EstimatorState::DEAD_RECKONING_ON_BOTTOM_ESTIMATE);
  EXPECT_LT(std::fabs(tr.final_error), 0.05);
  EXPECT_LT(tr.final_sigma, 0.1);
  EXPECT_GT(tr.last.time_since_altimeter, 4.8);
  EXPECT_LE(tr.max_consecutive_bad, 2);
}

TEST(HeightEstimator, ThirtyPercentMissingWithBurstsAndSpurious) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Scenario sc;
    sc.seed = seed;
    sc.spurious_rate = 0.03;
    double burst_end = -1.0;
    auto dropout = [&](double t, std::mt19937& rng) {
      std::uniform_real_distribution<double> u(0.0, 1.0);
      if (t < burst_end) return true;
      if (u(rng) < 0.01)  // a burst of up to 5 s starts
      {
        burst_end = t + 5.0 * u(rng);
        return true;
      }
      return u(rng) < 0.25;
    };
    const Trace tr = run(sc, 100.0, dropout);
    EXPECT_LT(std::fabs(tr.final_error), 0.05) << seed;
    EXPECT_LT(tr.final_sigma, 0.06) << seed;
    EXPECT_LE(tr.max_consecutive_bad, 3) << seed;
    EXPECT_GT(tr.last.rejected_returns, 0) << seed;  // the spurious returns were gated out
  }
}

TEST(HeightEstimator, LongTotalDropoutFallsBackToThePrior) {
  Scenario sc;
  sc.prior = 25.2;
  sc.prior_sigma = 0.3;
  const Trace tr = run(sc, 120.0, [](double, std::mt19937&) { return true; });
  EXPECT_EQ(tr.final_state, EstimatorState::DEAD_RECKONING_ON_PRIOR);
  EXPECT_EQ(tr.last.bottom_source, BottomSource::DVL_ALTITUDE);
  EXPECT_NEAR(tr.last.bottom_depth, 25.2, 0.05);
  EXPECT_GT(tr.final_sigma, 0.3);  // the prior's sigma, plus drift
  EXPECT_LT(tr.final_sigma, 0.4);
  EXPECT_EQ(tr.last.accepted_returns, 0);
  EXPECT_GT(tr.last.dropouts, 1000);
}

TEST(HeightEstimator, PriorFarOffIsReacquiredFromConsistentReturns) {
  Scenario sc;
  sc.prior = 22.0;  // 3 m shallower than the truth, 0.3 m sigma: first returns fall outside
  sc.prior_sigma = 0.3;
  const Trace tr = run(sc, 120.0, noDropout);
  EXPECT_EQ(tr.final_state, EstimatorState::ALTIMETER_LOCKED);
  EXPECT_LT(std::fabs(tr.final_error), 0.03);
  EXPECT_NEAR(tr.last.bottom_depth, sc.bottom, 0.05);
}

TEST(HeightEstimator, SpuriousReturnRejectedWhenLocked) {
  HeightEstimator est;
  est.setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  for (int k = 0; k < 50; ++k) {
    est.updatePressure(k * 0.1, 10.0);
    est.updateAltimeter(k * 0.1, 10.0);
  }
  EXPECT_EQ(est.updateAltimeter(5.0, 6.0), AltimeterVerdict::REJECTED_GATE);
  EXPECT_EQ(est.updateAltimeter(5.1, 14.0), AltimeterVerdict::REJECTED_GATE);
  EXPECT_EQ(est.updateAltimeter(5.2, 0.05), AltimeterVerdict::DROPOUT);  // inside the blanking
  EXPECT_EQ(est.updateAltimeter(5.3, 60.0), AltimeterVerdict::DROPOUT);  // beyond max range
  EXPECT_EQ(est.updateAltimeter(5.4, std::nan("")), AltimeterVerdict::DROPOUT);
  const HeightEstimate e = est.estimate(5.4);
  EXPECT_NEAR(e.height, 10.0, 0.01);
  EXPECT_EQ(e.state, EstimatorState::ALTIMETER_LOCKED);
}

TEST(HeightEstimator, PressureLossBoundedByPayoutDepth) {
  HeightEstimator est;
  est.setBottomPrior(0.0, 30.0, 0.2, BottomSource::KNOWN_DEPTH);
  // Only payout, never pressure: depth comes from the spooler depth + payout.
  for (int k = 0; k <= 100; ++k) est.updatePayout(k * 0.1, 0.2 * k * 0.1, 4.0);
  const HeightEstimate e = est.estimate(10.0);
  EXPECT_NEAR(e.sonde_depth, 6.0, 1e-6);
  EXPECT_GT(e.sonde_depth_sigma, 0.1);
  EXPECT_LT(e.sonde_depth_sigma, 0.2);
}

TEST(HeightEstimator, ConfigValidationNamesTheField) {
  EstimatorConfig c;
  EXPECT_TRUE(validateEstimatorConfig(c).empty());
  c.gate_sigma = 0.0;
  EXPECT_NE(validateEstimatorConfig(c).find("gate_sigma"), std::string::npos);
  c = EstimatorConfig();
  c.pressure_sigma = std::nan("");
  EXPECT_NE(validateEstimatorConfig(c).find("pressure_sigma"), std::string::npos);
}

}  // namespace endurance_sonde

namespace endurance_sonde {
TEST(HeightEstimator, EchoTravellingWithTheSondeIsNeverTakenForTheBottom) {
  HeightEstimator est;
  est.setBottomPrior(0.0, 30.0, 0.5, BottomSource::DVL_ALTITUDE);
  int reacquired = 0;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.1 * k;
    const double z = 5.0 + 0.25 * t;  // descending at 0.25 m/s
    est.updatePayout(t, z - 4.7, 4.7);
    est.updatePressure(t, z);
    // 10 s to 14 s: a steady echo at 1.5 m (fish, wake, the cable), moving with the sonde.
    const double range = (t >= 10.0 && t < 14.0) ? 1.5 : 30.0 - z;
    reacquired += est.updateAltimeter(t, range) == AltimeterVerdict::REACQUIRED ? 1 : 0;
    const HeightEstimate e = est.estimate(t);
    if (t > 3.0) {
      EXPECT_NEAR(e.height, 30.0 - z, 0.1) << t;
    }
  }
  EXPECT_EQ(reacquired, 0);
}

TEST(HeightEstimator, StationaryMultipathNeverPullsTheBottomDeeper) {
  HeightEstimator est;
  est.setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  for (int k = 0; k < 600; ++k) {
    const double t = 0.1 * k;
    est.updatePressure(t, 10.0);
    // First 10 s the real bottom at 10 m range, then only its double echo at 20 m.
    est.updateAltimeter(t, t < 10.0 ? 10.0 : 20.0);
  }
  EXPECT_NEAR(est.estimate(60.0).bottom_depth, 20.0, 0.05);
}

TEST(HeightEstimator, StaleAndOutOfWaterMeasurementsAreIgnored) {
  HeightEstimator est;
  est.setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  est.updatePressure(10.0, 0.05);  // at the surface
  EXPECT_EQ(est.updateAltimeter(10.0, 3.0), AltimeterVerdict::NOT_READY);
  est.updatePressure(11.0, 0.1);
  EXPECT_EQ(est.updateAltimeter(2.0, 15.0), AltimeterVerdict::STALE);  // clock went back
  est.updatePressure(3.0, 50.0);                                       // ignored too
  const HeightEstimate e = est.estimate(11.0);
  EXPECT_NEAR(e.sonde_depth, 0.1, 0.05);
  EXPECT_EQ(e.stale_measurements, 2);
}
}  // namespace endurance_sonde

namespace endurance_sonde {
TEST(HeightEstimator, WithoutAnyPriorAStillSondeAcquiresAFarBottom) {
  HeightEstimator est;  // no prior: the profiler holds the sonde still while LOST
  AltimeterVerdict last = AltimeterVerdict::DROPOUT;
  for (int k = 0; k < 30; ++k) {
    est.updatePressure(0.1 * k, 4.6);
    last = est.updateAltimeter(0.1 * k, 12.0);
    if (last == AltimeterVerdict::REACQUIRED) break;
  }
  EXPECT_EQ(last, AltimeterVerdict::REACQUIRED);
  EXPECT_NEAR(est.estimate(3.0).bottom_depth, 16.6, 0.05);
}
}  // namespace endurance_sonde
