// Operator requests run off the GUI thread: each request's call runs on a thread of its own, and
// the panel collects the answers (or "no answer within N s") from its refresh timer, so rviz never
// waits for the executive. A call that outlives its timeout is reported as timed out once; its
// late answer is dropped. ROS-free and Qt-free (the panel passes a std_srvs/Trigger call).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace endurance_mission {
namespace panel {

/// The answer to one request, as the caller saw it.
struct Outcome {
  bool answered = false;  // the service answered (false: not available, call failed, timed out)
  bool success = false;   // the executive accepted the request
  std::string message;    // its answer (why it refused), or why there was none
};

class AsyncRequests {
 public:
  using Clock = std::chrono::steady_clock;
  using Call = std::function<Outcome()>;

  struct Finished {
    std::string label;  // as submitted, e.g. "mission/pause"
    Outcome outcome;
  };

  AsyncRequests() = default;
  AsyncRequests(const AsyncRequests&) = delete;
  AsyncRequests& operator=(const AsyncRequests&) = delete;

  /// Starts `call` on a thread of its own; returns at once.
  void submit(const std::string& label, Call call, std::chrono::duration<double> timeout,
              Clock::time_point now = Clock::now());

  /// The requests that finished or timed out since the last poll, in submission order.
  std::vector<Finished> poll(Clock::time_point now = Clock::now());

  std::size_t pending() const { return pending_.size(); }

 private:
  struct Slot {
    std::mutex m;
    bool done = false;
    Outcome outcome;
  };
  struct Pending {
    std::string label;
    Clock::time_point deadline;
    double timeout_s;
    std::shared_ptr<Slot> slot;
  };
  std::vector<Pending> pending_;
};

}  // namespace panel
}  // namespace endurance_mission
