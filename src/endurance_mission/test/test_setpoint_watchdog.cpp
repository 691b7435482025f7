// The setpoint watchdog's rules, one test each, on a box lake with known distances; the keep-outs
// on the shipped lake; the envelope read from config/mission_envelope.yaml and its errors.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "endurance_common/params.h"
#include "endurance_common/yaml_params.h"
#include "endurance_mission/envelope_params.h"
#include "endurance_mission/setpoint_watchdog.h"
#include "endurance_mission/survey_map.h"

namespace {

using endurance_common::ParamError;
using endurance_common::ParamReader;
using endurance_mission::Envelope;
using endurance_mission::SetpointWatchdog;
using endurance_mission::WatchdogConfig;
using endurance_mission::WatchdogRule;
using endurance_mission::WatchdogSetpoint;
using endurance_mission::WatchdogVerdict;

// A lake 2 km x 1 km (x, y in [-1000, 1000] x [-500, 500]), 40 m deep, the hole at the origin,
// the glacier face the line x = -900 (the glacier west of it).
class BoxLake : public endurance_mission::LakeMap {
 public:
  double depthAt(const Eigen::Vector2d& p) const override {
    return marginDistance(p) > 0.0 ? 40.0 : 0.0;
  }
  double marginDistance(const Eigen::Vector2d& p) const override {
    return std::max(0.0, std::min({p.x() + 1000.0, 1000.0 - p.x(), p.y() + 500.0, 500.0 - p.y()}));
  }
  double glacierDistance(const Eigen::Vector2d& p) const override {
    return std::max(0.0, p.x() + 900.0);
  }
  Eigen::Vector2d hole() const override { return Eigen::Vector2d::Zero(); }
  double iceDraft() const override { return 3.2; }
};

WatchdogConfig config() {
  WatchdogConfig c;  // the envelope's defaults: 3-12 m, 1 m/s, shore 30 m, glacier 50 m, hole 15 m
  c.odom_timeout = 0.5;
  c.lookahead = 3.0;
  return c;
}

WatchdogSetpoint hold(double depth, double surge = 0.0, double sway = 0.0) {
  WatchdogSetpoint s;
  s.depth_mode = WatchdogSetpoint::kDepthHold;
  s.depth = depth;
  s.surge = surge;
  s.sway = sway;
  return s;
}

bool has(const WatchdogVerdict& v, WatchdogRule r) {
  return std::find(v.rules.begin(), v.rules.end(), r) != v.rules.end();
}

void expectSafe(const WatchdogSetpoint& s) {
  EXPECT_EQ(s.depth_mode, WatchdogSetpoint::kDepthIdle);
  EXPECT_EQ(s.heading_mode, WatchdogSetpoint::kHeadingRate);
  EXPECT_EQ(s.surge, 0.0);
  EXPECT_EQ(s.sway, 0.0);
  EXPECT_EQ(s.heave, 0.0);
  EXPECT_EQ(s.yaw_rate, 0.0);
}

class Watchdog : public ::testing::Test {
 protected:
  Watchdog() : wd_(std::make_shared<BoxLake>(), config()) {}
  // The vehicle at (x, y) and `depth`, heading `yaw`, at time t.
  void at(double x, double y, double depth, double yaw = 0.0, double t = 10.0) {
    ASSERT_TRUE(wd_.updateOdometry(t, Eigen::Vector3d(x, y, -depth), yaw));
  }
  WatchdogVerdict check(const WatchdogSetpoint& s, double t = 10.1) { return wd_.check(s, t); }
  SetpointWatchdog wd_;
};

TEST_F(Watchdog, SetpointInsideTheEnvelopePassesUnchanged) {
  at(200.0, 0.0, 5.0);
  WatchdogSetpoint s = hold(6.0, 0.5, 0.1);
  s.heading_mode = WatchdogSetpoint::kHeadingHold;
  s.heading = 1.0;
  const WatchdogVerdict v = check(s);
  EXPECT_FALSE(v.changed()) << v.summary();
  EXPECT_EQ(v.setpoint.surge, 0.5);
  EXPECT_EQ(v.setpoint.sway, 0.1);
  EXPECT_EQ(v.setpoint.depth, 6.0);
  EXPECT_EQ(v.setpoint.heading, 1.0);
  EXPECT_EQ(wd_.checked(), 1u);
  EXPECT_EQ(wd_.changedCount(), 0u);
}

TEST_F(Watchdog, NonFiniteFieldGivesTheSafeSetpoint) {
  at(200.0, 0.0, 5.0);
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    WatchdogSetpoint s = hold(6.0, 0.5);
    s.heading = bad;  // even a field the mode does not use
    const WatchdogVerdict v = check(s);
    ASSERT_EQ(v.rules.size(), 1u);
    EXPECT_EQ(v.rules[0], WatchdogRule::kNonFinite);
    expectSafe(v.setpoint);
  }
  EXPECT_EQ(wd_.count(WatchdogRule::kNonFinite), 2u);
}

TEST_F(Watchdog, UnknownModeGivesTheSafeSetpoint) {
  at(200.0, 0.0, 5.0);
  WatchdogSetpoint s = hold(6.0, 0.5);
  s.depth_mode = 7;
  WatchdogVerdict v = check(s);
  EXPECT_TRUE(has(v, WatchdogRule::kInvalidMode)) << v.summary();
  expectSafe(v.setpoint);
  s = hold(6.0, 0.5);
  s.heading_mode = 2;
  v = check(s);
  EXPECT_TRUE(has(v, WatchdogRule::kInvalidMode)) << v.summary();
  expectSafe(v.setpoint);
}

TEST_F(Watchdog, StaleOrMissingOdometryGivesTheSafeSetpoint) {
  WatchdogVerdict v = check(hold(6.0, 0.5), 1.0);  // none yet
  EXPECT_TRUE(has(v, WatchdogRule::kStaleOdometry));
  EXPECT_NE(v.summary().find("no odometry yet"), std::string::npos) << v.summary();
  expectSafe(v.setpoint);
  at(200.0, 0.0, 5.0, 0.0, 10.0);
  v = check(hold(6.0, 0.5), 10.5);  // exactly the timeout: still fresh
  EXPECT_FALSE(v.changed()) << v.summary();
  v = check(hold(6.0, 0.5), 10.6);
  EXPECT_TRUE(has(v, WatchdogRule::kStaleOdometry));
  EXPECT_NE(v.summary().find("no odometry for 0.6 s (timeout 0.5 s)"), std::string::npos)
      << v.summary();
  expectSafe(v.setpoint);
  // A non-finite pose does not refresh the odometry.
  EXPECT_FALSE(wd_.updateOdometry(10.6, Eigen::Vector3d(std::nan(""), 0.0, -5.0), 0.0));
  EXPECT_TRUE(has(check(hold(6.0), 10.7), WatchdogRule::kStaleOdometry));
  EXPECT_EQ(wd_.count(WatchdogRule::kStaleOdometry), 3u);
}

TEST_F(Watchdog, HoldDepthBelowTheCeilingIsClampedEverywhere) {
  at(200.0, 0.0, 8.0);
  WatchdogVerdict v = check(hold(20.0));
  EXPECT_TRUE(has(v, WatchdogRule::kDepthCeiling)) << v.summary();
  EXPECT_EQ(v.setpoint.depth, 12.0);
  EXPECT_EQ(v.setpoint.depth_mode, WatchdogSetpoint::kDepthHold);
  at(5.0, 0.0, 8.0);  // inside the hole zone too
  v = check(hold(20.0));
  EXPECT_EQ(v.setpoint.depth, 12.0);
}

TEST_F(Watchdog, HoldDepthAboveTheFloorIsClampedOutsideTheHoleZone) {
  at(200.0, 0.0, 5.0);
  WatchdogVerdict v = check(hold(1.0));
  EXPECT_TRUE(has(v, WatchdogRule::kDepthFloor)) << v.summary();
  EXPECT_EQ(v.setpoint.depth, 3.0);
  at(10.0, 5.0, 5.0);  // 11.2 m from the hole, inside its 15 m zone: the ascent may pass
  v = check(hold(1.0));
  EXPECT_FALSE(v.changed()) << v.summary();
  EXPECT_EQ(v.setpoint.depth, 1.0);
  at(14.0, 6.0, 5.0);  // 15.2 m
  EXPECT_TRUE(has(check(hold(1.0)), WatchdogRule::kDepthFloor));
}

TEST_F(Watchdog, DownwardHeavePastTheCeilingIsZeroed) {
  at(200.0, 0.0, 11.0);
  WatchdogSetpoint s;
  s.depth_mode = WatchdogSetpoint::kDepthVelocity;
  s.heave = -0.2;  // 11 m + 0.6 m in the 3 s look-ahead: passes
  EXPECT_FALSE(check(s).changed());
  s.heave = -0.5;  // 12.5 m: zeroed
  WatchdogVerdict v = check(s);
  EXPECT_TRUE(has(v, WatchdogRule::kHeaveCeiling)) << v.summary();
  EXPECT_EQ(v.setpoint.heave, 0.0);
  EXPECT_EQ(v.setpoint.depth_mode, WatchdogSetpoint::kDepthVelocity);
  s.heave = 0.3;  // up always passes, even below the ceiling
  at(200.0, 0.0, 13.0);
  EXPECT_FALSE(check(s).changed());
  s.depth_mode = WatchdogSetpoint::kDepthIdle;  // idle always passes
  EXPECT_FALSE(check(s).changed());
}

TEST_F(Watchdog, HorizontalSpeedIsLimited) {
  at(200.0, 0.0, 5.0);
  const WatchdogVerdict v = check(hold(5.0, 1.2, 1.6));  // 2 m/s
  EXPECT_TRUE(has(v, WatchdogRule::kSpeed)) << v.summary();
  EXPECT_NEAR(v.setpoint.surge, 0.6, 1e-12);
  EXPECT_NEAR(v.setpoint.sway, 0.8, 1e-12);
}

TEST_F(Watchdog, MotionTowardTheGlacierInsideTheKeepOutIsRemoved) {
  at(-860.0, 0.0, 5.0, M_PI);                      // 40 m from the face, facing west
  WatchdogVerdict v = check(hold(5.0, 0.5, 0.2));  // west 0.5, south 0.2 (sway = left)
  ASSERT_TRUE(has(v, WatchdogRule::kGlacier)) << v.summary();
  EXPECT_NE(v.summary().find("inside the 50 m keep-out from the glacier face (40 m away)"),
            std::string::npos)
      << v.summary();
  // The westward component is gone, the motion along the face stays.
  EXPECT_NEAR(v.setpoint.surge, 0.0, 1e-9);
  EXPECT_NEAR(v.setpoint.sway, 0.2, 1e-9);
  // Away from the face passes.
  at(-860.0, 0.0, 5.0, 0.0);
  EXPECT_FALSE(check(hold(5.0, 0.5)).changed());
  EXPECT_EQ(wd_.count(WatchdogRule::kGlacier), 1u);
}

TEST_F(Watchdog, MotionThatWouldEnterTheKeepOutWithinTheLookAheadIsRemoved) {
  at(-848.0, 0.0, 5.0, M_PI);  // 52 m from the face: 0.5 m/s x 3 s = 1.5 m stays outside
  EXPECT_FALSE(check(hold(5.0, 0.5)).changed());
  at(-849.0, 0.0, 5.0, M_PI);  // 51 m: 1.5 m of motion would end at 49.5 m
  const WatchdogVerdict v = check(hold(5.0, 0.5));
  ASSERT_TRUE(has(v, WatchdogRule::kGlacier)) << v.summary();
  EXPECT_NE(v.summary().find("within the look-ahead of"), std::string::npos) << v.summary();
  EXPECT_NEAR(v.setpoint.surge, 0.0, 1e-9);
}

TEST_F(Watchdog, MotionTowardTheShoreInsideTheKeepOutIsRemoved) {
  at(0.0, 480.0, 5.0, M_PI / 2);                   // 20 m from the north shore, facing north
  WatchdogVerdict v = check(hold(5.0, 0.3, 0.4));  // north 0.3, west 0.4
  ASSERT_TRUE(has(v, WatchdogRule::kShore)) << v.summary();
  EXPECT_NEAR(v.setpoint.surge, 0.0, 1e-9);
  EXPECT_NEAR(v.setpoint.sway, 0.4, 1e-9);
  at(0.0, 480.0, 5.0, -M_PI / 2);  // facing south: away
  EXPECT_FALSE(check(hold(5.0, 0.3)).changed());
}

TEST_F(Watchdog, ACornerRemovesTheWholeHorizontalCommand) {
  // 20 m from the north shore and 40 m from the glacier face, heading north-west.
  at(-860.0, 480.0, 5.0, 3 * M_PI / 4);
  const WatchdogVerdict v = check(hold(5.0, 0.5));
  EXPECT_TRUE(has(v, WatchdogRule::kShore)) << v.summary();
  EXPECT_TRUE(has(v, WatchdogRule::kGlacier)) << v.summary();
  EXPECT_NEAR(v.setpoint.surge, 0.0, 1e-9);
  EXPECT_NEAR(v.setpoint.sway, 0.0, 1e-9);
  // Yaw and depth are left to the source.
  EXPECT_EQ(v.setpoint.depth, 5.0);
}

TEST_F(Watchdog, KeepOutsDoNotApplyInTheHoleZone) {
  // A lake whose shore runs 10 m from the hole.
  class NarrowLake : public BoxLake {
    double marginDistance(const Eigen::Vector2d& p) const override {
      return std::max(0.0, 10.0 - p.y());
    }
  };
  SetpointWatchdog wd(std::make_shared<NarrowLake>(), config());
  ASSERT_TRUE(wd.updateOdometry(0.0, Eigen::Vector3d(0.0, 2.0, -2.0), M_PI / 2));
  EXPECT_FALSE(wd.check(hold(5.0, 0.3), 0.1).changed());
  ASSERT_TRUE(wd.updateOdometry(0.0, Eigen::Vector3d(0.0, -20.0, -5.0), M_PI / 2));
  EXPECT_TRUE(has(wd.check(hold(5.0, 0.3), 0.1), WatchdogRule::kShore));
}

TEST_F(Watchdog, InvalidConfigIsRefusedNamingTheField) {
  WatchdogConfig c = config();
  c.lookahead = 0.0;
  try {
    SetpointWatchdog wd(std::make_shared<BoxLake>(), c);
    FAIL() << "expected ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(std::string(e.what()), "lookahead = 0 s outside (0, 30] s");
  }
  c = config();
  c.odom_timeout = 20.0;
  EXPECT_THROW(SetpointWatchdog(std::make_shared<BoxLake>(), c), ParamError);
}

// On the shipped lake: the glacier face of config/lake/west_lake_bonney.yaml.
TEST(WatchdogShippedLake, GlacierKeepOut) {
  auto map = std::make_shared<endurance_mission::SurveyMap>(
      endurance_mission::SurveyMap::load(ENDURANCE_WORLD_YAML));
  SetpointWatchdog wd(map, config());
  ASSERT_TRUE(wd.updateOdometry(0.0, Eigen::Vector3d(-1200.0, 0.0, -6.0), M_PI));
  const WatchdogVerdict v = wd.check(hold(6.0, 0.5), 0.1);
  ASSERT_TRUE(has(v, WatchdogRule::kGlacier)) << v.summary();
  EXPECT_FALSE(has(v, WatchdogRule::kShore)) << v.summary();
  // What remains is along the face (it runs a little east of north here) and no faster.
  const Eigen::Vector2d out(-v.setpoint.surge, -v.setpoint.sway);  // facing west: body -> map
  EXPECT_LT(std::abs(out.x()), 0.01);
  EXPECT_LT(out.norm(), 0.02);
  ASSERT_TRUE(wd.updateOdometry(0.0, Eigen::Vector3d(-1200.0, 0.0, -6.0), 0.0));
  EXPECT_FALSE(wd.check(hold(6.0, 0.5), 0.1).changed());
}

// config/mission_envelope.yaml and readEnvelope's errors.
TEST(EnvelopeParams, ShippedFile) {
  ParamReader r(endurance_common::loadYamlFile(ENDURANCE_ENVELOPE_YAML), "mission_envelope: ");
  const Envelope e = endurance_mission::readEnvelope(r);
  EXPECT_EQ(e.min_transit_depth, 3.0);
  EXPECT_EQ(e.max_transit_depth, 12.0);
  EXPECT_EQ(e.max_transit_speed, 1.0);
  EXPECT_EQ(e.shore_keep_out, 30.0);
  EXPECT_EQ(e.glacier_keep_out, 50.0);
  EXPECT_EQ(e.cast_clearance, 2.0);
  EXPECT_EQ(e.hole_zone_radius, 15.0);
  EXPECT_EQ(r.unreadMessage(), "");
}

std::string envelopeError(const std::string& yaml) {
  ParamReader r(endurance_common::fromYaml(YAML::Load(yaml)));
  try {
    endurance_mission::readEnvelope(r);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(EnvelopeParams, ErrorsNameTheFieldAndTheRange) {
  EXPECT_EQ(envelopeError("{min_transit_depth: -1.0}"),
            "~min_transit_depth = -1 m outside [0, 50] m");
  EXPECT_EQ(envelopeError("{max_transit_depth: 0.0}"),
            "~max_transit_depth = 0 m outside (0, 100] m");
  EXPECT_EQ(envelopeError("{min_transit_depth: 8.0, max_transit_depth: 6.0}"),
            "~max_transit_depth = 6 m must be greater than ~min_transit_depth = 8 m");
  EXPECT_EQ(envelopeError("{max_transit_speed: 3.0}"),
            "~max_transit_speed = 3 m/s outside (0, 2] m/s");
  EXPECT_EQ(envelopeError("{shore_keep_out: 2000}"),
            "~shore_keep_out = 2000 m outside [0, 1000] m");
  EXPECT_EQ(envelopeError("{glacier_keep_out: -5}"),
            "~glacier_keep_out = -5 m outside [0, 1000] m");
  EXPECT_EQ(envelopeError("{cast_clearance: 25}"), "~cast_clearance = 25 m outside [0, 20] m");
  EXPECT_EQ(envelopeError("{hole_zone_radius: 500}"),
            "~hole_zone_radius = 500 m outside [0, 200] m");
  EXPECT_EQ(envelopeError("{hole_zone_radius: wide}"),
            "~hole_zone_radius must be a number, got a string");
}

TEST(EnvelopeParams, UnknownKeysAreLeftForTheCallerToWarnAbout) {
  ParamReader r(endurance_common::fromYaml(YAML::Load("{max_transit_depht: 10.0}")));
  const Envelope e = endurance_mission::readEnvelope(r);
  EXPECT_EQ(e.max_transit_depth, 12.0);
  EXPECT_EQ(r.unread(), std::vector<std::string>{"max_transit_depht"});
}

}  // namespace
