// Throughput of the navigation core. Prints `BENCH nav_predictions_per_s <v> 1/s` (OdomFilter
// predict step, one thread) and `BENCH nav_imu_updates_per_s <v> 1/s` (NavFilter::addImu, which
// adds the state history the USBL fixes need).
#include "endurance_nav/nav_filter.h"
#include "endurance_nav/odom_filter.h"

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <iostream>
#include <map>
#include <string>

namespace {

void benchPredict(benchmark::State& state) {
  endurance_nav::OdomFilter filter;
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.1, 0.2, 1.0).normalized()).toRotationMatrix();
  const Eigen::Vector3d f = r.transpose() * Eigen::Vector3d(0.01, -0.02, 9.80665);
  for (auto _ : state) {
    filter.predict(0.01, r, f);
    benchmark::DoNotOptimize(filter.covariance().data());
  }
  state.counters["rate"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(benchPredict)->MinTime(1.0)->UseRealTime();

void benchAddImu(benchmark::State& state) {
  endurance_nav::NavFilter filter{endurance_nav::NavFilterConfig()};
  endurance_nav::ImuSample imu;
  imu.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  imu.linear_acceleration = Eigen::Vector3d(0.01, -0.02, 9.80665);
  double t = 0.0;
  for (auto _ : state) {
    t += 0.01;
    imu.stamp = t;
    filter.addImu(imu);
    benchmark::DoNotOptimize(filter.stamp());
  }
  state.counters["rate"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(benchAddImu)->MinTime(1.0)->UseRealTime();

/// Collects the measured rates and prints them as BENCH lines at the end.
class BenchReporter : public benchmark::ConsoleReporter {
 public:
  // No colour codes: the BENCH lines must start their line.
  BenchReporter() : ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& run : runs) {
      const auto it = run.counters.find("rate");
      if (it != run.counters.end()) rates_[run.benchmark_name()] = it->second.value;
    }
  }
  void print() const {
    for (const auto& [name, rate] : rates_) {
      const char* label =
          name.find("benchPredict") == 0 ? "nav_predictions_per_s" : "nav_imu_updates_per_s";
      std::cout << "BENCH " << label << ' ' << static_cast<long long>(rate) << " 1/s" << std::endl;
    }
  }

 private:
  std::map<std::string, double> rates_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  BenchReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::cout << std::flush;
  reporter.print();
  benchmark::Shutdown();
  return 0;
}
