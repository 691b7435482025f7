// The height estimator and the binner on a real CTD cast with a bottom altimeter (see
// test/data/PROVENANCE.md): no one on this project wrote these numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "endurance_sonde/height_estimator.h"
#include "endurance_sonde/profile_binner.h"

namespace endurance_sonde {
namespace {
struct Scan {
  double time;          // [s]
  double depth;         // [m] from pressure: 1 dbar ~ 0.993 m in sea water at these depths
  double altitude;      // [m] altimeter, >= 95 = no bottom detected
  double temperature;   // [degC]
  double conductivity;  // [S/m]
};

std::vector<Scan> loadCast() {
  std::ifstream in(std::string(TEST_DATA_DIR) + "/sbe9_small_cast.csv");
  std::vector<Scan> scans;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream is(line);
    Scan s;
    double pressure;
    is >> s.time >> pressure >> s.altitude >> s.temperature >> s.conductivity;
    s.depth = 0.993 * pressure;
    scans.push_back(s);
  }
  return scans;
}

// Reference bottom depth straight from the record: median of depth + altitude over the scans
// where the altimeter sees the floor within 10 m.
double referenceBottom(const std::vector<Scan>& scans) {
  std::vector<double> b;
  for (const Scan& s : scans)
    if (s.altitude < 10.0) b.push_back(s.depth + s.altitude);
  std::nth_element(b.begin(), b.begin() + b.size() / 2, b.end());
  return b[b.size() / 2];
}
}  // namespace

TEST(RealCtdCast, FileIsComplete) {
  const std::vector<Scan> scans = loadCast();
  ASSERT_EQ(scans.size(), 11646u);
  const auto deepest = std::max_element(
      scans.begin(), scans.end(), [](const Scan& a, const Scan& b) { return a.depth < b.depth; });
  EXPECT_NEAR(deepest->depth, 17.0, 0.1);
  EXPECT_LT(deepest->altitude, 1.6);
}

TEST(RealCtdCast, EstimatorTracksTheRealAltimeterAndCoastsThroughDropouts) {
  const std::vector<Scan> scans = loadCast();
  const double bottom = referenceBottom(scans);
  for (const bool inject_dropouts : {false, true}) {
    EstimatorConfig config;
    // A ship-lowered CTD drifts over the shelf: the floor under it changes by decimetres within
    // a minute (17.2-18.2 m here), far faster than under an ice-picked vehicle.
    config.bottom_process_sigma = 0.05;
    HeightEstimator est(config);
    est.setBottomPrior(0.0, bottom + 1.0, 1.0, BottomSource::KNOWN_DEPTH);  // 1 m off, 1 m sigma
    std::vector<double> locked_errors;
    std::vector<double> coasting_errors;
    double bottom_lo = 1e9;
    double bottom_hi = -1e9;
    int surface_echoes = 0;
    int surface_echoes_rejected = 0;
    for (const Scan& s : scans) {
      est.updatePressure(s.time, s.depth);
      // Injected: every 20 s, 5 s without any altimeter line.
      const bool dropped = inject_dropouts && std::fmod(s.time, 20.0) < 5.0;
      AltimeterVerdict verdict = AltimeterVerdict::DROPOUT;
      if (!dropped) verdict = est.updateAltimeter(s.time, s.altitude, s.altitude < 95.0);
      // The rosette sees something at ~1.3 m while it soaks at 1 m depth: not the bottom.
      if (s.time > 133.5 && s.time < 134.1 && !dropped) {
        ++surface_echoes;
        surface_echoes_rejected += verdict == AltimeterVerdict::REJECTED_GATE ? 1 : 0;
      }
      const HeightEstimate e = est.estimate(s.time);
      // Below the surface clutter the real altimeter reading is the reference. It has its own
      // one-second excursions of a metre (fish, bottom features) that the gate rightly refuses,
      // so the comparison is statistical.
      if (s.depth < 2.0 || s.altitude > 15.0) continue;
      const double error = std::fabs(e.height - s.altitude);
      if (e.state == EstimatorState::ALTIMETER_LOCKED) {
        locked_errors.push_back(error);
        bottom_lo = std::min(bottom_lo, e.bottom_depth);
        bottom_hi = std::max(bottom_hi, e.bottom_depth);
      } else if (e.state == EstimatorState::DEAD_RECKONING_ON_BOTTOM_ESTIMATE) {
        coasting_errors.push_back(error);
      }
    }
    auto fractionBelow = [](const std::vector<double>& v, double limit) {
      return static_cast<double>(
                 std::count_if(v.begin(), v.end(), [&](double x) { return x < limit; })) /
             static_cast<double>(v.size());
    };
    const HeightEstimate final_estimate = est.estimate(scans.back().time);
    EXPECT_EQ(final_estimate.bottom_source, BottomSource::ALTIMETER);
    EXPECT_GT(final_estimate.stale_measurements, 0);  // the file has scans stamped 1.79 s mid-cast
    EXPECT_EQ(surface_echoes_rejected, surface_echoes);
    EXPECT_GT(surface_echoes, 5);
    // The locked bottom stays inside the span the record itself shows (17.2-18.2 m).
    EXPECT_GT(bottom_lo, 16.9) << inject_dropouts;
    EXPECT_LT(bottom_hi, 18.5) << inject_dropouts;
    ASSERT_GT(locked_errors.size(), 2000u) << inject_dropouts;
    EXPECT_GT(fractionBelow(locked_errors, 0.1), 0.9) << inject_dropouts;
    EXPECT_GT(fractionBelow(locked_errors, 0.3), 0.95) << inject_dropouts;
    if (inject_dropouts) {
      ASSERT_GT(coasting_errors.size(), 500u);
      EXPECT_GT(fractionBelow(coasting_errors, 0.2), 0.85);
    }
    std::printf(
        "real CTD, dropouts %d: locked %zu scans, %.1f %% within 0.1 m, %.1f %% within "
        "0.3 m; coasting %zu scans, %.1f %% within 0.2 m\n",
        inject_dropouts, locked_errors.size(), 100 * fractionBelow(locked_errors, 0.1),
        100 * fractionBelow(locked_errors, 0.3), coasting_errors.size(),
        coasting_errors.empty() ? 0.0 : 100 * fractionBelow(coasting_errors, 0.2));
  }
}

TEST(RealCtdCast, BinningKeepsEverySampleAndBracketsTheValues) {
  const std::vector<Scan> scans = loadCast();
  ProfileBinner binner(0.1);
  for (const Scan& s : scans) {
    SondeSampleData d;
    d.stamp = s.time;
    d.depth = s.depth;
    d.values.fill(std::nan(""));
    d.values[TEMPERATURE] = s.temperature;
    d.values[CONDUCTIVITY] = s.conductivity;
    binner.add(d);
  }
  const std::vector<ProfileBin> bins = binner.bins();
  unsigned total = 0;
  for (const ProfileBin& b : bins) {
    total += b.samples;
    EXPECT_EQ(b.count[PH], 0u);  // never measured here
    if (b.count[TEMPERATURE] == 0) continue;
    double lo = 1e9, hi = -1e9;
    for (const Scan& s : scans) {
      if (s.depth >= b.depth_min && s.depth < b.depth_max) {
        lo = std::min(lo, s.temperature);
        hi = std::max(hi, s.temperature);
      }
    }
    EXPECT_GE(b.mean[TEMPERATURE], lo - 1e-9);
    EXPECT_LE(b.mean[TEMPERATURE], hi + 1e-9);
    EXPECT_LE(b.stddev[TEMPERATURE], hi - lo + 1e-9);
  }
  EXPECT_EQ(total, scans.size());
  // Down and up through 0..16.8 m at 24 Hz: every 0.1 m bin of the water column is filled.
  EXPECT_DOUBLE_EQ(binner.filledFraction(0.5, 16.5), 1.0);
  // The halocline: warm surface water over a cooler, saltier layer.
  const auto at = [&](double depth) {
    for (const ProfileBin& b : bins)
      if (depth >= b.depth_min && depth < b.depth_max) return b;
    return ProfileBin();
  };
  EXPECT_GT(at(3.0).mean[TEMPERATURE], at(15.0).mean[TEMPERATURE] + 1.0);
  EXPECT_LT(at(3.0).mean[CONDUCTIVITY], at(15.0).mean[CONDUCTIVITY]);
}

}  // namespace endurance_sonde
