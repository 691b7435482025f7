// When the spooler driver talks to its Copley drive: a poll cycle (motor position, actual
// current, event status, latched faults) every poll period, commands as they are queued, and
// the reply timeout. ROS-free, so its timing is tested against a fake clock.
//
// The drive answers in order, one reply per command. Rules:
//  - A poll cycle is sent when none is outstanding and a poll period has passed since the last
//    one, also while replies to commands are still pending (they are answered first), so a slow
//    command reply never pauses the state stream.
//  - A poll cycle is outstanding until the reply to its last register arrives.
//  - The oldest pending reply is due reply_timeout after its command went out or after the
//    drive last answered, whichever is later; an overdue reply is lost: everything pending is
//    forgotten (the caller clears its parser).
//  - After a lost reply the line must fall quiet before anything is sent again: the drive's
//    replies carry no register, so a late answer to a forgotten command would otherwise be taken
//    for the answer to the next one (a position read as the latched faults is a false fault).
//    Nothing is sent until quiet_time (0.4 x reply_timeout) has passed without an answer; answers
//    that arrive in the meantime are unsolicited (the caller's parser drops and counts them) and
//    restart the wait.
//    Commands queued meanwhile are kept and go out first, in order.
//  - Poll periods run on the caller's clock `t` (sim time in simulation); reply timeouts on the
//    wall clock `wall`, since how long a drive takes to answer is a property of the line.
#pragma once

#include "endurance_driver/protocol/copley.h"

#include <cstddef>
#include <deque>
#include <vector>

namespace endurance_driver {

class CopleyScheduler {
 public:
  CopleyScheduler(double poll_period, double reply_timeout, int node = -1);

  struct Step {
    bool clear_pending = false;                   // replies overdue: forget everything pending
    std::vector<protocol::copley::Command> send;  // in order
  };

  /// At time `t` [s] (wall clock `wall` [s]), with `pending` replies awaited and the commands
  /// queued since the last step: what to do. The caller sends `send` and registers each command
  /// with its parser.
  Step step(double t, double wall, std::size_t pending,
            std::deque<protocol::copley::Command> queued);

  /// Replies arrived at wall time `wall` [s]; `poll_complete` when one of them answered the poll
  /// cycle's last register.
  void replies(double wall, bool poll_complete);

  /// True when `command` is the last register of a poll cycle.
  static bool completesPoll(const protocol::copley::Command& command);
  /// True when `reply` carries the motor position: its arrival is the payout's time of validity
  /// (the cycle's other replies come later).
  static bool readsPosition(const protocol::copley::Reply& reply);

  bool pollOutstanding() const { return poll_outstanding_; }
  /// True while waiting for the line to fall quiet after a lost reply.
  bool quieting() const { return quiet_; }

 private:
  double poll_period_;
  double reply_timeout_;
  double quiet_time_;  // [s, wall] silence that ends the wait after a lost reply
  int node_;
  double last_poll_ = -1e300;
  double oldest_pending_since_ = 0.0;  // [s, wall] when the oldest pending reply became due
  bool poll_outstanding_ = false;
  bool quiet_ = false;                 // waiting for the line to fall quiet after a lost reply
  double quiet_since_ = 0.0;           // [s, wall] the loss or the latest answer since
  std::deque<protocol::copley::Command> deferred_;  // queued while quieting
};

}  // namespace endurance_driver
