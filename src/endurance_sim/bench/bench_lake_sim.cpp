// Physics throughput of the lake simulator: one fixed step of the 6-DOF dynamics with the
// contact model, in open water and resting against the ice (every ice sample point active).
// Prints `BENCH <name> <value> <unit>` lines for `make bench`.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>

#include "endurance_sim/simulator.h"

namespace {

std::string configDir() { return LAKE_CONFIG_DIR; }

std::shared_ptr<const endurance_sim::LakeWorld> world() {
  static const auto w = std::make_shared<const endurance_sim::LakeWorld>(
      endurance_sim::LakeWorld::load(configDir() + "/lake/west_lake_bonney.yaml"));
  return w;
}

endurance_sim::Simulator makeSim(double x, double z) {
  endurance_sim::SimConfig cfg = endurance_sim::SimConfig::load(configDir() + "/sim.yaml");
  cfg.initial_pose = endurance_sim::InitialPose{x, 0.0, z, 0.0};
  return endurance_sim::Simulator(
      world(), endurance_sim::VehicleModel::load(configDir() + "/vehicle.yaml"), cfg);
}

void stepOpenWater(benchmark::State& state) {
  endurance_sim::Simulator sim = makeSim(300.0, -20.0);
  // The vertical pair cancels the net buoyancy so the vehicle stays in open water.
  const std::vector<double> hover = {0.0, 0.0, 0.0, 0.0, -12.5, -12.5};
  for (auto _ : state) {
    sim.setThrustCommand(hover);
    sim.step();
  }
  state.counters["dt"] = sim.dt();
}

void stepAgainstIce(benchmark::State& state) {
  endurance_sim::Simulator sim = makeSim(5.0, -4.0);
  for (int i = 0; i < 4000; ++i) {
    sim.step();  // come to rest against the ice first
  }
  for (auto _ : state) {
    sim.step();
  }
  state.counters["dt"] = sim.dt();
}

BENCHMARK(stepOpenWater)->MinTime(0.5);
BENCHMARK(stepAgainstIce)->MinTime(0.5);

// Console output as usual, plus one BENCH line per figure.
class BenchReporter : public benchmark::ConsoleReporter {
 public:
  // No colour codes: the BENCH lines must start at the beginning of a line.
  BenchReporter() : benchmark::ConsoleReporter(benchmark::ConsoleReporter::OO_None) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      const double seconds = r.GetAdjustedRealTime() * 1e-9;  // default time unit: ns
      const std::string name =
          r.benchmark_name().find("OpenWater") != std::string::npos ? "open_water" : "ice_contact";
      const auto dt = r.counters.find("dt");
      std::printf("BENCH lake_sim_step_%s_us %.3f us\n", name.c_str(), seconds * 1e6);
      if (dt != r.counters.end() && seconds > 0.0) {
        std::printf("BENCH lake_sim_max_real_time_factor_%s %.0f x\n", name.c_str(),
                    dt->second.value / seconds);
      }
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  BenchReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  return 0;
}
