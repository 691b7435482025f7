#include <gtest/gtest.h>

#include <stdexcept>

#include "endurance_sim/lag_pacer.h"

namespace endurance_sim {
namespace {

TEST(LagPacer, HoldsTheLakeAtTheSlowestLiveConsumer) {
  LagPacer p({{"nav/odom", 0.25}, {"camera_up/camera_info", 0.15}}, 1.0);
  // Nobody heard yet: nothing to wait for (the consumers may not have started).
  EXPECT_EQ(p.blocking(100.0, 0.0), -1);
  p.observe(0, 99.9, 100.0, 10.0);
  EXPECT_EQ(p.blocking(100.1, 10.0), -1);   // 0.2 s ahead of the estimate
  EXPECT_EQ(p.blocking(100.16, 10.0), 0);   // 0.26 s ahead: wait for the filter
  p.observe(1, 100.0, 100.1, 10.0);
  p.observe(0, 100.1, 100.1, 10.0);
  EXPECT_EQ(p.blocking(100.14, 10.0), -1);
  EXPECT_EQ(p.blocking(100.16, 10.0), 1);   // a frame overdue: wait for the camera
  EXPECT_NEAR(p.stats(0).max_lag, 0.1, 1e-9);
  EXPECT_EQ(p.stats(0).messages, 2u);
}

TEST(LagPacer, ASilentConsumerStopsPacingUntilItPublishesAgain) {
  LagPacer p({{"nav/odom", 0.25}}, 1.0);
  p.observe(0, 50.0, 50.0, 10.0);
  EXPECT_EQ(p.blocking(51.0, 10.5), 0);
  EXPECT_EQ(p.blocking(51.0, 11.01), -1);  // killed: after 1 s of wall clock the lake goes on
  p.observe(0, 80.0, 80.0, 40.0);          // respawned
  EXPECT_EQ(p.blocking(80.3, 40.0), 0);
}

TEST(LagPacer, UnstampedMessagesSayNothing) {
  LagPacer p({{"x", 0.1}}, 1.0);
  p.observe(0, 0.0, 10.0, 1.0);
  EXPECT_EQ(p.blocking(20.0, 1.0), -1);
  p.observe(0, 9.95, 10.0, 1.0);
  p.observe(0, 5.0, 10.0, 1.0);  // an older stamp never moves the mark back
  EXPECT_EQ(p.blocking(10.04, 1.0), -1);
  EXPECT_EQ(p.blocking(10.06, 1.0), 0);
  p.charge(0, 0.5);
  EXPECT_DOUBLE_EQ(p.stats(0).held_wall, 0.5);
}

TEST(LagPacer, RefusesNonPositiveLagsNamingTheTopic) {
  try {
    LagPacer p({{"nav/odom", 0.0}}, 1.0);
    FAIL() << "accepted max_lag 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nav/odom"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LagPacer({}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace endurance_sim
