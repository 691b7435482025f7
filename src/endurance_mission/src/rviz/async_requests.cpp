#include "endurance_mission/rviz/async_requests.h"

#include <cstdio>
#include <exception>
#include <thread>
#include <utility>

namespace endurance_mission {
namespace panel {

void AsyncRequests::submit(const std::string& label, Call call,
                           std::chrono::duration<double> timeout, Clock::time_point now) {
  auto slot = std::make_shared<Slot>();
  pending_.push_back(
      {label, now + std::chrono::duration_cast<Clock::duration>(timeout), timeout.count(), slot});
  // Detached: the thread owns only its slot, so a call that never returns holds nothing of the
  // panel's, and the panel may go away before it ends.
  std::thread([slot, call = std::move(call)] {
    Outcome o;
    try {
      o = call();
    } catch (const std::exception& e) {
      o = {false, false, std::string("call failed: ") + e.what()};
    }
    std::lock_guard<std::mutex> lock(slot->m);
    slot->outcome = std::move(o);
    slot->done = true;
  }).detach();
}

std::vector<AsyncRequests::Finished> AsyncRequests::poll(Clock::time_point now) {
  std::vector<Finished> out;
  std::vector<Pending> still;
  for (auto& p : pending_) {
    bool done = false;
    Outcome o;
    {
      std::lock_guard<std::mutex> lock(p.slot->m);
      done = p.slot->done;
      if (done) o = p.slot->outcome;
    }
    if (done) {
      out.push_back({p.label, std::move(o)});
    } else if (now >= p.deadline) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "no answer within %.1f s", p.timeout_s);
      out.push_back({p.label, Outcome{false, false, buf}});
    } else {
      still.push_back(std::move(p));
    }
  }
  pending_ = std::move(still);
  return out;
}

}  // namespace panel
}  // namespace endurance_mission
