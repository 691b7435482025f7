#include "endurance_sim/lag_pacer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace endurance_sim {

LagPacer::LagPacer(std::vector<Consumer> consumers, double stale_after)
    : consumers_(std::move(consumers)),
      stats_(consumers_.size()),
      stamp_(consumers_.size(), -1.0),
      last_wall_(consumers_.size(), 0.0),
      stale_after_(stale_after) {
  if (!(stale_after > 0.0) || !std::isfinite(stale_after)) {
    throw std::invalid_argument("pace stale_after must be > 0 s (wall clock)");
  }
  for (const Consumer& c : consumers_) {
    if (!(c.max_lag > 0.0) || !std::isfinite(c.max_lag)) {
      throw std::invalid_argument("pace max_lag of '" + c.name + "' must be > 0 s (sim time)");
    }
  }
}

void LagPacer::observe(std::size_t i, double stamp, double sim_time, double wall) {
  if (i >= consumers_.size() || !std::isfinite(stamp) || stamp <= 0.0) {
    return;  // an unstamped message says nothing of how far its node has got
  }
  stamp_[i] = std::max(stamp_[i], stamp);
  last_wall_[i] = wall;
  Stats& s = stats_[i];
  ++s.messages;
  s.max_lag = std::max(s.max_lag, sim_time - stamp);
}

int LagPacer::blocking(double next_sim_time, double wall) const {
  for (std::size_t i = 0; i < consumers_.size(); ++i) {
    const bool alive = stamp_[i] > 0.0 && wall - last_wall_[i] <= stale_after_;
    if (alive && next_sim_time - stamp_[i] > consumers_[i].max_lag) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void LagPacer::charge(std::size_t i, double held_wall) {
  if (i < stats_.size() && held_wall > 0.0) stats_[i].held_wall += held_wall;
}

}  // namespace endurance_sim
