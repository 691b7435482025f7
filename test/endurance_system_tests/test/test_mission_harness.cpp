// Short missions through the in-process harness (simulator dynamics, the emulators' protocol
// bytes, the drivers' parsers and conversions, the navigation filter, guidance and control).
// The bench (bench_nav_missions) runs the randomized kilometre-long ones.
#include <gtest/gtest.h>

#include <cmath>

#include "endurance_system_tests/mission_harness.h"

namespace endurance_system_tests {
namespace {

const MissionHarness& harness() {
  static const MissionHarness h(CONFIG_DIR, NAV_FILTER_YAML);
  return h;
}

TEST(MissionHarness, OutAndBackReturnsToTheHole) {
  MissionSpec spec;
  spec.plan = endurance_mission::outAndBack(150.0, 0.0, 5.0, 0.5);
  spec.seed = 11;
  const MissionResult r = harness().run(spec);
  ASSERT_TRUE(r.completed) << "after " << r.duration << " s";
  // Every instrument's bytes were parsed, none rejected (the emulators write valid frames).
  EXPECT_GT(r.imu_frames, 50000u);
  EXPECT_GT(r.dvl_frames, 2500u);
  EXPECT_GT(r.depth_frames, 5000u);
  EXPECT_GT(r.usbl_frames, 80u);
  EXPECT_EQ(r.parse_errors, 0u);
  // From 5 m east of the hole out to 150 m east and back to the hole: ~295 m of path.
  EXPECT_NEAR(r.distance, 295.0, 20.0);
  EXPECT_GT(r.fixes_accepted, 50u);
  // Stated tolerances: aided within 1.5 m of the truth at the hole, DR within 1 % of distance,
  // the vehicle itself within the hole's acceptance radius plus the aided error.
  EXPECT_LT(r.return_error_aided, 1.5);
  EXPECT_LT(r.return_error_dr, 0.01 * r.distance);
  // The aided estimate ends inside its own reported 99.9 % error ellipse (chi-square, 2 dof).
  EXPECT_GE(r.return_nees_aided, 0.0);
  EXPECT_LT(r.return_nees_aided, 13.82);
  EXPECT_LT(r.final_hole_distance, 2.0 + r.return_error_aided + 1.0);
  EXPECT_EQ(r.bottom_contacts, 0u);
  EXPECT_EQ(r.wall_contacts, 0u);
}

TEST(MissionHarness, RestsUnderTheIceAtEveryPointButTheLast) {
  MissionSpec spec;
  spec.plan = {{60.0, 0.0, 5.0, 0.5}, {60.0, 60.0, 5.0, 0.5}, {0.0, 0.0, 5.0, 0.5}};
  spec.seed = 17;
  const MissionResult transit = harness().run(spec);
  spec.rest_time = 120.0;
  const MissionResult rests = harness().run(spec);
  ASSERT_TRUE(transit.completed && rests.completed);
  // Two rests of 120 s at the first two points: the mission is about 240 s longer.
  EXPECT_GT(rests.duration - transit.duration, 0.9 * 2.0 * 120.0);
  EXPECT_LT(rests.duration - transit.duration, 2.0 * 120.0 + 120.0);
  // In transit the vehicle stays at 5 m, 1.8 m under the 3.2 m ice; resting it floats up to it.
  EXPECT_GT(transit.min_depth_below_ice, 1.0);
  EXPECT_LT(rests.min_depth_below_ice, transit.min_depth_below_ice - 0.5);
  EXPECT_EQ(rests.bottom_contacts, 0u);
  EXPECT_EQ(rests.wall_contacts, 0u);
  EXPECT_LT(rests.return_error_aided, 1.5);
}

TEST(MissionHarness, SameSeedSameMission) {
  MissionSpec spec;
  spec.plan = endurance_mission::outAndBack(40.0, M_PI / 2.0, 5.0, 0.5);
  spec.seed = 3;
  const MissionResult a = harness().run(spec);
  const MissionResult b = harness().run(spec);
  ASSERT_TRUE(a.completed);
  EXPECT_DOUBLE_EQ(a.return_error_aided, b.return_error_aided);
  EXPECT_DOUBLE_EQ(a.distance, b.distance);
  spec.seed = 4;
  const MissionResult c = harness().run(spec);
  EXPECT_NE(a.return_error_aided, c.return_error_aided);
}

TEST(MissionHarness, MultipathOffTwinDiffersOnlyByTheMultipath) {
  // The fault usbl_multipath offsets every fix; with the emulator's multipath off the mission is
  // the clean one, draw for draw (the bench's multipath-cost figure pairs missions this way).
  MissionSpec spec;
  spec.plan = endurance_mission::outAndBack(40.0, M_PI / 2.0, 5.0, 0.5);
  spec.seed = 5;
  const MissionResult clean = harness().run(spec);
  spec.multipath_fault = true;
  const MissionResult faulty = harness().run(spec);
  spec.usbl_multipath = false;
  const MissionResult off = harness().run(spec);
  ASSERT_TRUE(clean.completed && faulty.completed && off.completed);
  EXPECT_DOUBLE_EQ(off.return_error_aided, clean.return_error_aided);
  EXPECT_EQ(off.fixes_accepted, clean.fixes_accepted);
  EXPECT_EQ(off.fixes_rejected, clean.fixes_rejected);
  EXPECT_GT(faulty.fixes_rejected, clean.fixes_rejected);  // offset fixes are caught
}

TEST(MissionHarness, LegsAreCheckedAgainstTheLake) {
  // From the hole towards the glacier face (x ~ -1240 m): the last stretch is within 100 m.
  EXPECT_TRUE(harness().legInWater({0.0, 0.0}, {-200.0, 0.0}, 5.0, 100.0));
  EXPECT_FALSE(harness().legInWater({0.0, 0.0}, {-1200.0, 0.0}, 5.0, 100.0));
  EXPECT_FALSE(harness().legInWater({0.0, 0.0}, {0.0, 5000.0}, 5.0, 0.0));  // off the grid
}

TEST(MissionHarness, BadConfigDirectoryNamesTheFile) {
  try {
    MissionHarness bad("/nonexistent/config", NAV_FILTER_YAML);
    FAIL() << "loaded a missing configuration";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/config"), std::string::npos) << e.what();
  }
  try {
    MissionHarness bad(CONFIG_DIR, "/nonexistent/nav_filter.yaml");
    FAIL() << "loaded a missing navigation configuration";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/nav_filter.yaml"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace endurance_system_tests
