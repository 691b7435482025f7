#include <gtest/gtest.h>

#include "endurance_driver/rejection_watch.h"

namespace endurance_driver {
namespace {

TEST(RejectionWatch, RaisedOnlyAfterTheAlarmSpanOfRejectionsWithoutAGoodFrame) {
  RejectionWatch w(5.0, 3);
  w.update(10, 0, 0.0);  // good frames so far
  EXPECT_FALSE(w.rejecting());
  w.update(10, 1, 1.0);  // rejections start
  w.update(10, 2, 3.0);
  EXPECT_FALSE(w.rejecting());
  w.update(10, 5, 5.9);
  EXPECT_FALSE(w.rejecting());  // 4.9 s
  w.update(10, 6, 6.0);
  EXPECT_TRUE(w.rejecting());
  EXPECT_DOUBLE_EQ(w.rejectingFor(), 5.0);
  EXPECT_EQ(w.rejectedSinceGood(), 6u);
  // One good frame clears it.
  w.update(11, 6, 6.1);
  EXPECT_FALSE(w.rejecting());
  EXPECT_DOUBLE_EQ(w.rejectingFor(), 0.0);
  EXPECT_EQ(w.rejectedSinceGood(), 0u);
}

TEST(RejectionWatch, TooFewRejectionsOrOccasionalBadFramesNeverRaiseIt) {
  RejectionWatch w(5.0, 3);
  w.update(0, 2, 0.0);
  w.update(0, 2, 100.0);  // two bad frames and silence: a line glitch, not a settings mismatch
  EXPECT_FALSE(w.rejecting());
  // Good frames keep arriving between the bad ones.
  RejectionWatch g(5.0, 3);
  for (int i = 0; i < 100; ++i) {
    g.update(static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(i / 2), i * 1.0);
    EXPECT_FALSE(g.rejecting()) << i;
  }
}

TEST(RejectionWatch, AParserResetStartsTheWatchAgain) {
  RejectionWatch w(2.0, 3);
  w.update(0, 5, 0.0);
  w.update(0, 9, 3.0);
  EXPECT_TRUE(w.rejecting());
  w.update(0, 0, 3.5);  // counters back to zero
  EXPECT_FALSE(w.rejecting());
  w.update(0, 4, 4.0);
  EXPECT_FALSE(w.rejecting());
  w.update(0, 6, 6.0);
  EXPECT_TRUE(w.rejecting());
}

}  // namespace
}  // namespace endurance_driver
