// nav_replay --bag FILE --out DIR [--no-usbl]
// Re-navigates a mission bag offline (no roscore) and writes trajectory_dr.csv,
// trajectory_aided.csv, fixes.csv, ground_truth.csv and error_over_time.csv (when sim/ground_truth
// is in the bag) and summary.json into DIR.
#include "endurance_nav/replay.h"

#include <cstdio>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  endurance_nav::ReplayOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--bag" && i + 1 < argc) {
      options.bag = argv[++i];
    } else if (arg == "--out" && i + 1 < argc) {
      options.out_dir = argv[++i];
    } else if (arg == "--no-usbl") {
      options.use_usbl = false;
    } else {
      std::fprintf(stderr,
                   "usage: nav_replay --bag FILE --out DIR [--no-usbl]\n(unknown argument '%s')\n",
                   arg.c_str());
      return 2;
    }
  }
  if (options.bag.empty() || options.out_dir.empty()) {
    std::fprintf(stderr, "usage: nav_replay --bag FILE --out DIR [--no-usbl]\n");
    return 2;
  }
  const auto r = endurance_nav::replayBag(options);
  if (!r.ok) {
    std::fprintf(stderr, "nav_replay: %s\n", r.error.c_str());
    return 1;
  }
  std::printf(
      "nav_replay: %.0f s of data, %zu messages in %.2f s (%.0fx real time); distance %.1f m",
      r.bag_duration, r.input_messages, r.wall_time,
      r.wall_time > 0.0 ? r.bag_duration / r.wall_time : 0.0, r.distance);
  if (r.have_truth) {
    std::printf("; return error DR %.2f m, aided %.2f m", r.return_error_dr, r.return_error_aided);
  }
  std::printf("; fixes accepted %u rejected %u\n", r.fixes_accepted, r.fixes_rejected);
  return 0;
}
