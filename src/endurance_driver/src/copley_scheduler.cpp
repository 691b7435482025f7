#include "endurance_driver/copley_scheduler.h"

#include <stdexcept>

namespace endurance_driver {

namespace copley = protocol::copley;

namespace {
constexpr std::uint16_t kPollRegisters[] = {copley::kRegMotorPosition, copley::kRegActualCurrent,
                                            copley::kRegEventStatus, copley::kRegLatchedFaults};
}  // namespace

CopleyScheduler::CopleyScheduler(double poll_period, double reply_timeout, int node)
    : poll_period_(poll_period),
      reply_timeout_(reply_timeout),
      quiet_time_(0.4 * reply_timeout),
      node_(node) {
  if (!(poll_period > 0.0) || !(reply_timeout > 0.0)) {
    throw std::invalid_argument("CopleyScheduler: poll period and reply timeout must be > 0");
  }
}

bool CopleyScheduler::completesPoll(const copley::Command& command) {
  return command.type == copley::Command::Type::kGet && command.reg == copley::kRegLatchedFaults;
}

bool CopleyScheduler::readsPosition(const copley::Reply& reply) {
  return reply.type == copley::Reply::Type::kValue && reply.has_command &&
         reply.command.type == copley::Command::Type::kGet &&
         reply.command.reg == copley::kRegMotorPosition;
}

CopleyScheduler::Step CopleyScheduler::step(double t, double wall, std::size_t pending,
                                            std::deque<copley::Command> queued) {
  Step out;
  if (pending > 0 && wall - oldest_pending_since_ > reply_timeout_) {
    out.clear_pending = true;
    pending = 0;
    poll_outstanding_ = false;
    quiet_ = true;
    quiet_since_ = wall;
  }
  deferred_.insert(deferred_.end(), queued.begin(), queued.end());
  if (quiet_) {
    if (wall - quiet_since_ <= quiet_time_) return out;
    quiet_ = false;
  }
  out.send.assign(deferred_.begin(), deferred_.end());
  deferred_.clear();
  if (!poll_outstanding_ && t - last_poll_ >= poll_period_) {
    last_poll_ = t;
    poll_outstanding_ = true;
    for (std::uint16_t reg : kPollRegisters) out.send.push_back(copley::getCommand(reg, node_));
  }
  if (!out.send.empty() && pending == 0) oldest_pending_since_ = wall;
  return out;
}

void CopleyScheduler::replies(double wall, bool poll_complete) {
  if (quiet_) {
    quiet_since_ = wall;  // a late answer: the line is not quiet yet
    return;
  }
  if (poll_complete) poll_outstanding_ = false;
  oldest_pending_since_ = wall;  // the next pending reply is due reply_timeout from now
}

}  // namespace endurance_driver
