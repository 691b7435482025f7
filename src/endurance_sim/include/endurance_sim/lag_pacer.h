#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace endurance_sim {

// Bounded-lag pacing of the simulator by the nodes that consume it. Above real time the simulated
// world runs ahead of the software under test by its processing latency times the real-time factor
// (a 25 ms loop is 0.25 s of sim time at 10 x), and on a loaded machine by more: the camera skips
// frames, the drivers' replies come late, and what a run measures depends on the machine's load.
// Each paced consumer publishes a message whose header stamp is the sim time it has processed up
// to (the navigation filter's odometry, the camera's frames); the simulator does not step past
// that stamp + max_lag. A consumer not heard from for stale_after seconds of wall clock (dead,
// restarting, not started) stops pacing until it publishes again, so a crash never stalls the lake.
// ROS-free: times are plain seconds (sim time of the stamps, a monotonic wall clock).
class LagPacer {
 public:
  struct Consumer {
    std::string name;  // e.g. the topic
    double max_lag;    // [s, sim time] > 0
  };
  struct Stats {
    double held_wall = 0.0;  // [s] wall clock spent waiting for this consumer
    double max_lag = 0.0;    // [s, sim time] the largest lag seen when it published
    std::size_t messages = 0;
  };

  // Throws std::invalid_argument naming the consumer when max_lag <= 0 or stale_after <= 0.
  LagPacer(std::vector<Consumer> consumers, double stale_after);

  // Consumer i published a message stamped `stamp` (sim time), received at `wall` while the
  // simulator was at `sim_time`.
  void observe(std::size_t i, double stamp, double sim_time, double wall);
  // The first consumer that must catch up before the simulator steps to `next_sim_time` at wall
  // time `wall`, or -1 when it may step.
  int blocking(double next_sim_time, double wall) const;
  // Wall time spent waiting, charged to consumer i.
  void charge(std::size_t i, double held_wall);

  std::size_t size() const { return consumers_.size(); }
  const Consumer& consumer(std::size_t i) const { return consumers_[i]; }
  const Stats& stats(std::size_t i) const { return stats_[i]; }
  double staleAfter() const { return stale_after_; }

 private:
  std::vector<Consumer> consumers_;
  std::vector<Stats> stats_;
  std::vector<double> stamp_;      // [s, sim] latest stamp heard, < 0 before the first
  std::vector<double> last_wall_;  // [s, wall] when it was heard
  double stale_after_;
};

}  // namespace endurance_sim
