// Offline re-navigation throughput. Writes a 2-hour synthetic mission bag (AHRS 100 Hz, DVL 4 Hz,
// two depth sensors, USBL every 3 s, ground truth 10 Hz; drivers' message types) into the system
// temporary directory, replays it through nav_replay's reader with the DR and the aided filter,
// and prints
//   BENCH nav_replay_x_realtime <v> x        mission time / wall time of the replay
//   BENCH nav_replay_msgs_per_s <v> 1/s      input messages per wall second through the filters
// Bag generation is not timed. The bag is removed afterwards.
#include "endurance_nav/replay.h"
#include "endurance_nav/synthetic_bag.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

int main() {
  using endurance_nav::Mounting;
  endurance_nav::SyntheticConfig sc;
  // A lawnmower that keeps the vehicle busy for two hours at 0.5 m/s.
  sc.waypoints = {{0.0, 0.0}};
  for (int leg = 0; leg < 12; ++leg) {
    const double x = 100.0 + 40.0 * leg;
    sc.waypoints.emplace_back(x, leg % 2 == 0 ? -140.0 : 140.0);
    sc.waypoints.emplace_back(x, leg % 2 == 0 ? 140.0 : -140.0);
  }
  sc.waypoints.emplace_back(0.0, 0.0);
  sc.imu_rate = 100.0;
  sc.max_duration = 7200.0;
  sc.seed = 77;
  const Mounting mounting = endurance_nav::defaultMounting();
  endurance_nav::applyMounting(mounting, &sc);
  const std::string bag = (std::filesystem::temp_directory_path() /
                           ("endurance_nav_bench_" + std::to_string(::getpid()) + ".bag"))
                              .string();
  std::string error;
  std::size_t written = 0;
  if (!endurance_nav::writeSyntheticBag(sc, mounting, bag, 1000.0, &written, &error)) {
    std::fprintf(stderr, "bench_nav_replay: %s\n", error.c_str());
    return 1;
  }
  endurance_nav::ReplayOptions options;
  options.bag = bag;
  const auto r = endurance_nav::replayBag(options);
  std::filesystem::remove(bag);
  if (!r.ok) {
    std::fprintf(stderr, "bench_nav_replay: %s\n", r.error.c_str());
    return 1;
  }
  std::printf(
      "# %.0f s of data, %zu input messages, %.2f s wall; return error DR %.2f m aided %.2f m\n",
      r.bag_duration, r.input_messages, r.wall_time, r.return_error_dr, r.return_error_aided);
  std::printf("BENCH nav_replay_x_realtime %.0f x\n", r.bag_duration / r.wall_time);
  std::printf("BENCH nav_replay_msgs_per_s %.0f 1/s\n",
              static_cast<double>(r.input_messages) / r.wall_time);
  return 0;
}
