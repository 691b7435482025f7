#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "endurance_common/params.h"
#include "endurance_mission/ice_pick.h"

using endurance_mission::IcePickConfig;
using endurance_mission::IcePickDetector;
using endurance_mission::IcePickInput;
using endurance_mission::IcePickState;

namespace {

// A vehicle floating up from `depth0` at `rise` m/s until the ice at `ice` m stops it, with
// depth noise of the depth sensor (deterministic, +-3 mm) and a horizontal drift `drift` m/s.
struct Float {
  double depth0 = 5.0, rise = 0.15, ice = 4.0, drift = 0.01;
  IcePickInput at(double t) const {
    IcePickInput in;
    in.t = t;
    const double d = std::max(ice, depth0 - rise * t);
    in.depth = d + 0.003 * std::sin(7.0 * t);
    in.depth_rate = (d > ice ? -rise : 0.0) + 0.005 * std::cos(5.0 * t);
    in.horizontal_speed = drift;
    return in;
  }
};

IcePickState runUntil(IcePickDetector& det, const Float& f, double t_end, double dt = 0.1) {
  for (double t = 0.0; t <= t_end; t += dt) det.update(f.at(t));
  return det.state();
}

}  // namespace

TEST(IcePick, ContactThenSettledFromTheMeasurementsAlone) {
  IcePickDetector det{IcePickConfig()};
  det.start(0.0);
  const Float f;  // reaches the ice at 6.7 s
  EXPECT_EQ(runUntil(det, f, 6.0), IcePickState::RISING);
  EXPECT_EQ(runUntil(det, f, 9.5), IcePickState::CONTACT) << det.reason();
  EXPECT_NE(det.reason().find("rise stopped at 4"), std::string::npos) << det.reason();
  EXPECT_EQ(runUntil(det, f, 16.0), IcePickState::SETTLED) << det.reason();
}

TEST(IcePick, AStopInMidWaterIsNotTheIce) {
  IcePickDetector det{IcePickConfig()};
  det.start(0.0);
  Float neutral;
  neutral.ice = 9.0;  // the vehicle stalls at 9 m (e.g. trimmed heavy): not the ice at 4 +- 1.5 m
  neutral.depth0 = 10.0;
  EXPECT_EQ(runUntil(det, neutral, 60.0), IcePickState::RISING);
  EXPECT_NE(det.reason().find("not at the ice"), std::string::npos) << det.reason();
  EXPECT_EQ(runUntil(det, neutral, 200.0), IcePickState::FAILED);
  EXPECT_NE(det.reason().find("not settled against the ice after 180 s"), std::string::npos);
}

TEST(IcePick, DriftingAlongTheIceIsNotSettledAndSinkingLeavesIt) {
  IcePickDetector det{IcePickConfig()};
  det.start(0.0);
  Float drifting;
  drifting.drift = 0.2;  // a current pushes the vehicle along the underside
  EXPECT_EQ(runUntil(det, drifting, 30.0), IcePickState::CONTACT);
  IcePickInput sink = drifting.at(31.0);
  sink.depth_rate = 0.1;
  EXPECT_EQ(det.update(sink), IcePickState::RISING);
  EXPECT_NE(det.reason().find("left the ice"), std::string::npos);
}

TEST(IcePick, UnknownHorizontalSpeedIsJudgedOnDepthAndTheBumpIsRecorded) {
  IcePickDetector det{IcePickConfig()};
  det.start(0.0);
  Float f;
  f.drift = std::numeric_limits<double>::quiet_NaN();  // DVL out of range under the ice
  for (double t = 0.0; t <= 20.0; t += 0.1) {
    IcePickInput in = f.at(t);
    if (std::fabs(t - 6.7) < 0.05) in.vertical_accel = 1.2;  // the touch
    det.update(in);
  }
  EXPECT_EQ(det.state(), IcePickState::SETTLED);
  EXPECT_TRUE(det.bumpSeen());
}

TEST(IcePick, AnInvalidConfigNamesTheField) {
  IcePickConfig c;
  c.stop_rate = 0.0;
  EXPECT_THROW(IcePickDetector{c}, endurance_common::ParamError);
  try {
    IcePickDetector{c};
  } catch (const endurance_common::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("stop_rate = 0 m/s outside"), std::string::npos);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// A vehicle that was holding its transit depth is "stopped" the moment its vertical thrusters go
// idle: that is not the touch, even within the contact tolerance.
TEST(IcePick, AStopBeforeAnyRiseIsNotTheTouch) {
  endurance_mission::IcePickConfig c;
  c.contact_depth = 4.0;
  c.contact_tolerance = 1.5;  // wide enough to include the 5 m transit depth
  c.min_rise = 0.3;
  endurance_mission::IcePickDetector d(c);
  d.start(0.0);
  endurance_mission::IcePickInput in;
  for (double t = 0.0; t <= 5.0; t += 0.1) {  // still at 5 m for 5 s
    in.t = t;
    in.depth = 5.0;
    in.depth_rate = 0.0;
    in.horizontal_speed = 0.0;
    d.update(in);
  }
  EXPECT_EQ(d.state(), endurance_mission::IcePickState::RISING) << d.reason();
  // Then it rises 1 m and stops at the ice: the touch.
  double depth = 5.0;
  double t = 5.0;
  for (; depth > 4.0; t += 0.1) {
    depth -= 0.01;
    in.t = t;
    in.depth = depth;
    in.depth_rate = -0.1;
    d.update(in);
  }
  for (double end = t + 3.0; t <= end; t += 0.1) {
    in.t = t;
    in.depth = depth;
    in.depth_rate = 0.0;
    d.update(in);
  }
  EXPECT_EQ(d.state(), endurance_mission::IcePickState::CONTACT) << d.reason();
}
