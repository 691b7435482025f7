// The spooler driver's drive scheduling against a fake clock: poll rate, outstanding polls,
// commands between polls, reply timeouts measured from the drive's last answer.
#include "endurance_driver/copley_scheduler.h"

#include <gtest/gtest.h>

#include <deque>
#include <stdexcept>
#include <vector>

namespace endurance_driver {
namespace {

namespace copley = protocol::copley;

std::deque<copley::Command> none() { return {}; }

std::deque<copley::Command> oneCommand() {
  copley::Command c;
  c.type = copley::Command::Type::kSet;
  c.reg = 0x24;
  c.value = 21;
  return {c};
}

TEST(CopleyScheduler, PollsAtItsRateWhenTheDriveAnswers) {
  CopleyScheduler s(0.1, 0.5);
  std::vector<double> polls;
  for (int k = 0; k <= 100; ++k) {  // 1 s in 10 ms steps
    const double t = 0.01 * k;
    const auto step = s.step(t, t, 0, none());
    EXPECT_FALSE(step.clear_pending);
    if (!step.send.empty()) {
      polls.push_back(t);
      ASSERT_EQ(step.send.size(), 4u);  // position, current, event status, latched faults
      EXPECT_EQ(step.send[0].reg, copley::kRegMotorPosition);
      EXPECT_TRUE(CopleyScheduler::completesPoll(step.send.back()));
      s.replies(t + 0.005, true);  // the drive answers within 5 ms
    }
  }
  ASSERT_GE(polls.size(), 10u);
  for (std::size_t i = 1; i < polls.size(); ++i) {
    EXPECT_GE(polls[i] - polls[i - 1], 0.1 - 1e-9);
    EXPECT_LE(polls[i] - polls[i - 1], 0.11 + 1e-9);  // the next 10 ms step at the latest
  }
}

TEST(CopleyScheduler, OnlyAPositionValueReadsThePosition) {
  copley::Reply r;
  r.type = copley::Reply::Type::kValue;
  r.has_command = true;
  r.command = copley::getCommand(copley::kRegMotorPosition);
  EXPECT_TRUE(CopleyScheduler::readsPosition(r));
  r.command = copley::getCommand(copley::kRegActualCurrent);
  EXPECT_FALSE(CopleyScheduler::readsPosition(r));  // another register
  r.command = copley::getCommand(copley::kRegMotorPosition);
  r.type = copley::Reply::Type::kError;
  EXPECT_FALSE(CopleyScheduler::readsPosition(r));  // the drive refused
  r.type = copley::Reply::Type::kValue;
  r.has_command = false;
  EXPECT_FALSE(CopleyScheduler::readsPosition(r));  // unsolicited
  r.has_command = true;
  r.command = copley::setCommand(copley::kRegMotorPosition, 5);
  EXPECT_FALSE(CopleyScheduler::readsPosition(r));  // a write
}

TEST(CopleyScheduler, NoNewPollWhileOneIsOutstandingUntilTheReplyTimesOut) {
  CopleyScheduler s(0.1, 0.5);
  ASSERT_EQ(s.step(0.0, 0.0, 0, none()).send.size(), 4u);
  for (double t = 0.1; t <= 0.5 + 1e-9; t += 0.1) {
    const auto step = s.step(t, t, 4, none());  // four replies still pending
    EXPECT_TRUE(step.send.empty()) << t;
    EXPECT_FALSE(step.clear_pending) << t;
  }
  const auto late = s.step(0.51, 0.51, 4, none());
  EXPECT_TRUE(late.clear_pending);  // lost: forget them
  EXPECT_TRUE(late.send.empty());   // and let the line fall quiet first
  EXPECT_TRUE(s.quieting());
  EXPECT_TRUE(s.step(0.7, 0.7, 0, none()).send.empty());
  EXPECT_EQ(s.step(0.72, 0.72, 0, none()).send.size(), 4u);  // quiet for 0.2 s: a clean poll
}

TEST(CopleyScheduler, LateAnswersAfterALostReplyAreNeverPairedWithNewCommands) {
  CopleyScheduler s(0.1, 0.5);
  ASSERT_EQ(s.step(0.0, 0.0, 0, none()).send.size(), 4u);
  ASSERT_TRUE(s.step(0.6, 0.6, 4, none()).clear_pending);
  // The forgotten poll's answers trickle in late; a command is queued meanwhile.
  s.replies(0.7, false);
  EXPECT_TRUE(s.step(0.75, 0.75, 0, oneCommand()).send.empty());
  s.replies(0.9, false);
  EXPECT_TRUE(s.step(1.05, 1.05, 0, none()).send.empty());  // 0.15 s after the last late answer
  const auto resumed = s.step(1.15, 1.15, 0, none());
  ASSERT_EQ(resumed.send.size(), 5u);  // the kept command first, then a clean poll cycle
  EXPECT_EQ(resumed.send[0].type, copley::Command::Type::kSet);
  EXPECT_EQ(resumed.send[1].reg, copley::kRegMotorPosition);
  EXPECT_FALSE(s.quieting());
}

TEST(CopleyScheduler, PollsOnTheCallersClockAndTimesRepliesOnTheWall) {
  // Ten times real time: 0.1 s of sim time between polls is 10 ms of wall clock, and a reply
  // 40 ms late on the wall (0.4 s of sim time) is not overdue.
  CopleyScheduler s(0.1, 0.1);
  ASSERT_EQ(s.step(0.0, 0.0, 0, none()).send.size(), 4u);
  EXPECT_FALSE(s.step(0.4, 0.04, 4, none()).clear_pending);
  s.replies(0.045, true);
  EXPECT_EQ(s.step(0.5, 0.05, 0, none()).send.size(), 4u);
}

TEST(CopleyScheduler, CommandsGoOutAtOnceAndDoNotPausePolls) {
  CopleyScheduler s(0.1, 0.5);
  ASSERT_EQ(s.step(0.0, 0.0, 0, none()).send.size(), 4u);
  s.replies(0.004, true);
  // A command at 0.05 goes out on the next step, ahead of any poll.
  const auto cmd = s.step(0.05, 0.05, 0, oneCommand());
  ASSERT_EQ(cmd.send.size(), 1u);
  EXPECT_EQ(cmd.send[0].type, copley::Command::Type::kSet);
  // Its reply is still pending at 0.1: the poll goes out anyway, queued behind it.
  const auto poll = s.step(0.1, 0.1, 1, none());
  EXPECT_EQ(poll.send.size(), 4u);
  EXPECT_FALSE(poll.clear_pending);
  EXPECT_TRUE(s.pollOutstanding());
}

TEST(CopleyScheduler, TimeoutRunsFromTheDrivesLastAnswer) {
  CopleyScheduler s(0.1, 0.5);
  ASSERT_EQ(s.step(0.0, 0.0, 0, oneCommand()).send.size(), 5u);  // command + poll cycle
  // The drive answers slowly but steadily: one reply at 0.4 (the command's), more pending.
  s.replies(0.4, false);
  EXPECT_FALSE(s.step(0.6, 0.6, 4, none()).clear_pending);   // 0.2 s since its last answer
  EXPECT_FALSE(s.step(0.89, 0.89, 4, none()).clear_pending);  // 0.49 s: not yet overdue
  EXPECT_TRUE(s.step(0.91, 0.91, 4, none()).clear_pending);
}

TEST(CopleyScheduler, RejectsNonPositivePeriods) {
  EXPECT_THROW(CopleyScheduler(0.0, 0.5), std::invalid_argument);
  EXPECT_THROW(CopleyScheduler(0.1, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace endurance_driver
