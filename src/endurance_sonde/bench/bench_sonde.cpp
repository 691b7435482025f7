// Monte-Carlo cast bench: >= 500 randomised casts of the profiler against the physical cast
// plant (bottom 5-40 m below the ice, altimeter dropout bursts up to 5 s and 30 % of the readings
// missing, spurious echoes, sonde sampling at ~10 Hz), plus casts through a 30 m water column for
// the duration figure, plus the per-step cost of the profiler (Google Benchmark).
// Every figure goes to stdout as `BENCH <name> <value> <unit>`.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "endurance_sonde/cast_runner.h"

namespace endurance_sonde {
namespace {
ProfilerConfig profilerConfig() {
  ProfilerConfig c;
  c.estimator.altimeter_offset = 0.3;  // the altimeter face is 0.3 m below the pressure port
  return c;
}

void monteCarlo() {
  constexpr int kCasts = 500;
  constexpr int kCasts30m = 40;
  std::mt19937 rng(20260112);
  int contacts = 0;
  int within = 0;
  int succeeded = 0;
  double bins = 0.0;
  double miss = 0.0;
  double worst_error = 0.0;
  double min_height = 1e9;
  for (int i = 0; i < kCasts; ++i) {
    const CastScenario sc = randomScenario(rng);
    const CastReport r = runCast(sc, profilerConfig());
    contacts += r.bottom_contact ? 1 : 0;
    succeeded += r.outcome == Outcome::SUCCEEDED ? 1 : 0;
    const double error = r.turned_around ? std::fabs(r.true_height_at_turn - 1.0) : 1e9;
    within += error <= 0.1 ? 1 : 0;
    worst_error = std::max(worst_error, error);
    bins += r.bins_filled;
    miss += r.altimeter_miss_fraction;
    min_height = std::min(min_height, r.min_true_height);
  }
  double minutes = 0.0;
  for (int i = 0; i < kCasts30m; ++i) {
    const CastScenario sc = randomScenario(rng, 30.0, 30.0);
    minutes += runCast(sc, profilerConfig()).duration / 60.0;
  }
  // Harsher than the acceptance model: soft floors that return almost nothing beyond 5-20 m,
  // so most of the descent runs on the DVL prior and the speed limit without lock.
  constexpr int kSoftCasts = 100;
  int soft_contacts = 0;
  int soft_within = 0;
  double soft_minutes = 0.0;
  for (int i = 0; i < kSoftCasts; ++i) {
    CastScenario sc = randomScenario(rng);
    sc.plant.soft_bottom_range = 5.0 + 15.0 * std::uniform_real_distribution<double>(0, 1)(rng);
    const CastReport r = runCast(sc, profilerConfig());
    soft_contacts += r.bottom_contact ? 1 : 0;
    soft_within += r.turned_around && std::fabs(r.true_height_at_turn - 1.0) <= 0.1 ? 1 : 0;
    soft_minutes += r.duration / 60.0;
  }
  std::printf("BENCH sonde_casts %d count\n", kCasts);
  std::printf("BENCH sonde_bottom_contacts %d count\n", contacts);
  std::printf("BENCH sonde_final_height_within_pct %.2f %%\n", 100.0 * within / kCasts);
  std::printf("BENCH sonde_bins_filled_pct %.3f %%\n", 100.0 * bins / kCasts);
  std::printf("BENCH sonde_cast_minutes %.2f min\n", minutes / kCasts30m);
  std::printf("BENCH sonde_succeeded_pct %.2f %%\n", 100.0 * succeeded / kCasts);
  std::printf("BENCH sonde_final_height_error_max %.3f m\n", worst_error);
  std::printf("BENCH sonde_min_true_height %.3f m\n", min_height);
  std::printf("BENCH sonde_altimeter_missing_pct %.1f %%\n", 100.0 * miss / kCasts);
  std::printf("BENCH sonde_soft_bottom_contacts %d count\n", soft_contacts);
  std::printf("BENCH sonde_soft_bottom_final_height_within_pct %.2f %%\n",
              100.0 * soft_within / kSoftCasts);
  std::printf("BENCH sonde_soft_bottom_cast_minutes %.2f min\n", soft_minutes / kSoftCasts);
}

// One control step of the jerk-limited tracker while cruising (both constraint searches run).
void BM_TrackerStep(benchmark::State& state) {
  JerkLimitedTracker tracker(MotionLimits{0.6, 0.15, 0.3});
  tracker.reset(0.0);
  double target = 30.0;
  for (auto _ : state) {
    const MotionState& s = tracker.step(target, 0.25, 0.05);
    if (tracker.atRest(1e-3, target)) target = -target;
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_TrackerStep)->MinTime(0.2)->Unit(benchmark::kNanosecond);

// One 10 Hz estimator cycle: payout, pressure and altimeter updates and the estimate.
void BM_EstimatorCycle(benchmark::State& state) {
  HeightEstimator estimator;
  estimator.setBottomPrior(0.0, 30.0, 0.5, BottomSource::DVL_ALTITUDE);
  double t = 0.0;
  double payout = 0.0;
  for (auto _ : state) {
    t += 0.1;
    payout = std::fmod(payout + 0.025, 20.0);
    estimator.updatePayout(t, payout, 4.3);
    estimator.updatePressure(t, 4.3 + payout);
    estimator.updateAltimeter(t, 30.0 - 4.3 - payout);
    benchmark::DoNotOptimize(estimator.estimate(t));
  }
}
BENCHMARK(BM_EstimatorCycle)->MinTime(0.2)->Unit(benchmark::kNanosecond);

// Prints each benchmark run as a BENCH line instead of the library's table.
class BenchLineReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const std::string name = run.benchmark_name();
      const char* figure = name.find("Tracker") != std::string::npos ? "sonde_tracker_step_ns"
                                                                     : "sonde_estimator_cycle_ns";
      std::printf("BENCH %s %.1f ns\n", figure, run.GetAdjustedRealTime());
    }
  }
};
}  // namespace
}  // namespace endurance_sonde

int main(int argc, char** argv) {
  endurance_sonde::monteCarlo();
  benchmark::Initialize(&argc, argv);
  endurance_sonde::BenchLineReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  return 0;
}
