// Whether a driver is rejecting every frame it receives: bytes arrive and frame, but none passes
// (a wrong address, unit or output format; a recording re-parsed with another vehicle's
// settings). ROS-free: fed the parser's counters and the time, it gives the verdict that the
// driver's diagnostics and log report.
#pragma once

#include <cstdint>

namespace endurance_driver {

class RejectionWatch {
 public:
  /// `alarm` [s]: how long every frame must have been rejected (and at least `min_rejected`
  /// frames) before the verdict is raised.
  explicit RejectionWatch(double alarm = 5.0, std::uint64_t min_rejected = 3)
      : alarm_(alarm), min_rejected_(min_rejected) {}

  /// The parser's totals at time `now` [s]: good frames and rejected ones (checksum failures,
  /// truncated and malformed frames). A good frame, or counters that went back (the parser was
  /// reset), clears the watch.
  void update(std::uint64_t good, std::uint64_t rejected, double now) {
    if (good != good_seen_ || rejected < rejected_) {
      good_seen_ = good;
      rejected_at_good_ = rejected;
      since_ = -1.0;
    } else if (rejected > rejected_at_good_ && since_ < 0.0) {
      since_ = now;
    }
    now_ = now;
    rejected_ = rejected;
  }

  /// True when every frame since the last good one (at least min_rejected) has been rejected
  /// for alarm seconds or more.
  bool rejecting() const {
    return since_ >= 0.0 && now_ - since_ >= alarm_ && rejectedSinceGood() >= min_rejected_;
  }
  /// [s] how long every frame has been rejected (0 when not).
  double rejectingFor() const { return since_ >= 0.0 ? now_ - since_ : 0.0; }
  /// Frames rejected since the last good one.
  std::uint64_t rejectedSinceGood() const { return rejected_ - rejected_at_good_; }

 private:
  double alarm_;
  std::uint64_t min_rejected_;
  std::uint64_t good_seen_ = 0, rejected_at_good_ = 0, rejected_ = 0;
  double since_ = -1.0;  // [s] since when frames have been rejected without a good one (-1: not)
  double now_ = 0.0;
};

}  // namespace endurance_driver
