#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "endurance_sonde/ice_pick_detector.h"

namespace endurance_sonde {
namespace {
VehicleMotion motion(double stamp, double depth_rate, double horizontal_speed) {
  VehicleMotion m;
  m.stamp = stamp;
  m.depth_rate = depth_rate;
  m.horizontal_speed = horizontal_speed;
  return m;
}
}  // namespace

TEST(IcePickDetector, RestingOnlyWhenStillInBothDirections) {
  IcePickDetector d;  // 0.03 m/s vertical, 0.05 m/s horizontal, 1 s timeout
  IcePickDecision r = d.decide(0.0);
  EXPECT_FALSE(r.resting);
  EXPECT_EQ(r.reason, IcePickReason::NO_STATE);

  d.update(motion(10.0, 0.0, 0.0));
  r = d.decide(10.0);
  EXPECT_TRUE(r.resting);
  EXPECT_EQ(r.reason, IcePickReason::RESTING);
  // At the limits is still resting (the limits are inclusive).
  d.update(motion(10.1, -0.03, 0.05));
  EXPECT_TRUE(d.decide(10.1).resting);

  d.update(motion(10.2, -0.04, 0.0));  // still floating up
  r = d.decide(10.2);
  EXPECT_FALSE(r.resting);
  EXPECT_EQ(r.reason, IcePickReason::VERTICAL);
  EXPECT_NE(r.message.find("rising"), std::string::npos) << r.message;
  d.update(motion(10.3, 0.04, 0.0));  // sinking
  r = d.decide(10.3);
  EXPECT_EQ(r.reason, IcePickReason::VERTICAL);
  EXPECT_NE(r.message.find("sinking"), std::string::npos) << r.message;

  d.update(motion(10.4, 0.0, 0.06));  // sliding along the ice
  r = d.decide(10.4);
  EXPECT_FALSE(r.resting);
  EXPECT_EQ(r.reason, IcePickReason::HORIZONTAL);
  EXPECT_NE(r.message.find("drifting"), std::string::npos) << r.message;
}

TEST(IcePickDetector, StaleAndInvalidStatesAreNotResting) {
  IcePickConfig c;
  c.timeout = 0.5;
  IcePickDetector d(c);
  d.update(motion(100.0, 0.0, 0.0));
  EXPECT_TRUE(d.decide(100.5).resting);  // exactly the timeout: still fresh
  const IcePickDecision stale = d.decide(100.6);
  EXPECT_FALSE(stale.resting);
  EXPECT_EQ(stale.reason, IcePickReason::STALE);
  EXPECT_NE(stale.message.find("old"), std::string::npos) << stale.message;
  EXPECT_TRUE(d.decide(99.0).resting);  // a clock behind the stamp is no staleness
  EXPECT_TRUE(d.decideAtAge(0.5).resting);
  EXPECT_EQ(d.decideAtAge(0.500001).reason, IcePickReason::STALE);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  d.update(motion(101.0, nan, 0.0));
  EXPECT_EQ(d.decide(101.0).reason, IcePickReason::INVALID);
  d.update(motion(101.1, 0.0, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(d.decide(101.1).reason, IcePickReason::INVALID);
  EXPECT_FALSE(d.decide(101.1).resting);
}

TEST(IcePickDetector, BadConfigNamesTheField) {
  IcePickConfig c;
  c.max_horizontal_speed = 0.0;
  EXPECT_NE(validateIcePickConfig(c).find("max_horizontal_speed"), std::string::npos);
  EXPECT_THROW(IcePickDetector{c}, std::invalid_argument);
  c = IcePickConfig();
  c.timeout = std::nan("");
  EXPECT_NE(validateIcePickConfig(c).find("timeout"), std::string::npos);
  EXPECT_EQ(validateIcePickConfig(IcePickConfig()), "");
}

}  // namespace endurance_sonde
