// The sonde-side device models: the winch drive on the sim clock, the hanging sonde and its
// altimeter against the lake bottom.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "endurance_sim/emulators/device_models.h"
#include "test_helpers.h"

namespace endurance_sim {
namespace emulators {
namespace {

using test::lake;

std::string feed(SpoolerModel& m, const std::string& commands) {
  return m.handle(reinterpret_cast<const std::uint8_t*>(commands.data()), commands.size());
}

// Velocity mode at 5000 counts/s = 0.05 m/s (1e5 counts/m).
SpoolerModel runningWinch() {
  SpoolerConfig c;
  c.counts_per_meter = 1.0e5;
  SpoolerModel m(c);
  EXPECT_EQ(feed(m, "s r0x24 11\rs r0x2f 50000\r"), "ok\rok\r");
  return m;
}

TEST(SpoolerClock, PayoutDependsOnSimTimeNotOnHowOftenItIsStepped) {
  // Regular 20 ms calls, one call for the whole interval, and random late calls (up to 2 s of
  // sim time between them, as at a high real-time factor) all pay out the same cable.
  SpoolerModel regular = runningWinch();
  SpoolerModel single = runningWinch();
  SpoolerModel late = runningWinch();
  const double t0 = 1000.0;
  regular.advanceTo(t0);
  single.advanceTo(t0);
  late.advanceTo(t0);
  for (int i = 1; i <= 500; ++i) {
    regular.advanceTo(t0 + 0.02 * i);
  }
  EXPECT_EQ(single.advanceTo(t0 + 10.0), 0.0);
  std::mt19937 rng(7);
  double t = t0;
  while (t < t0 + 10.0) {
    t = std::min(t0 + 10.0, t + std::uniform_real_distribution<double>(0.001, 2.0)(rng));
    late.advanceTo(t);
  }
  EXPECT_NEAR(regular.payout(), 0.5, 1e-9);
  EXPECT_NEAR(single.payout(), 0.5, 1e-9);
  EXPECT_NEAR(late.payout(), 0.5, 1e-9);
}

TEST(SpoolerClock, FirstCallOnlySetsTheClock) {
  SpoolerModel m = runningWinch();
  m.advanceTo(5000.0);  // a sim that starts at a large time does not pay out 5000 s of cable
  EXPECT_EQ(m.payout(), 0.0);
  m.advanceTo(5001.0);
  EXPECT_NEAR(m.payout(), 0.05, 1e-9);
}

TEST(SpoolerClock, ClockGoingBackOrLeapingIsNotMotion) {
  SpoolerModel m = runningWinch();
  m.advanceTo(10.0);
  m.advanceTo(12.0);
  EXPECT_NEAR(m.payout(), 0.1, 1e-9);
  m.advanceTo(3.0);  // the simulator restarted
  EXPECT_NEAR(m.payout(), 0.1, 1e-9);
  m.advanceTo(4.0);
  EXPECT_NEAR(m.payout(), 0.15, 1e-9);
  const double jump = m.advanceTo(4.0 + 10.0 * SpoolerModel::kMaxGap);
  EXPECT_NEAR(jump, 10.0 * SpoolerModel::kMaxGap, 1e-9);
  EXPECT_NEAR(m.payout(), 0.15, 1e-9);
  EXPECT_EQ(m.advanceTo(std::numeric_limits<double>::quiet_NaN()), 0.0);
  m.advanceTo(5.0 + 10.0 * SpoolerModel::kMaxGap);
  EXPECT_NEAR(m.payout(), 0.2, 1e-9);
}

TEST(SpoolerClock, PositionMoveEndsOnTargetWhateverTheCallPattern) {
  SpoolerConfig c;
  c.counts_per_meter = 1.0e5;
  SpoolerModel m(c);
  // Trapezoidal move to 2 m at 0.1 m/s, 0.1 m/s^2.
  EXPECT_EQ(feed(m, "s r0x24 21\rs r0xca 200000\rs r0xcb 100000\rs r0xcc 1000\rt 1\r"),
            "ok\rok\rok\rok\rok\r");
  m.advanceTo(0.0);
  m.advanceTo(7.3);  // one late call in the middle of the move
  EXPECT_GT(m.payout(), 0.5);
  EXPECT_LT(m.payout(), 2.0);
  m.advanceTo(40.0);
  EXPECT_NEAR(m.payout(), 2.0, 1e-9);
  EXPECT_EQ(feed(m, "g r0xa0\r"), "v 0\r");  // trajectory finished
}

VehicleState vehicleAt(double x, double y, double z) {
  VehicleState v;
  v.position = Eigen::Vector3d(x, y, z);
  return v;
}

TEST(SondeHang, HangsBelowTheHullAndStopsOnTheFloor) {
  const VehicleState v = vehicleAt(300.0, -100.0, -4.0);
  const double bottom = lake()->bottomZ(300.0, -100.0);
  // Stowed: port 0.5 m under the hull bottom (0.8 m under base_link), face 0.3 m lower.
  SondeHang h = hangSonde(v, 1.6, 0.5, 0.3, 0.0, *lake());
  EXPECT_NEAR(h.port.z(), -5.3, 1e-9);
  EXPECT_NEAR(h.face.z(), -5.6, 1e-9);
  EXPECT_NEAR(h.height, -5.6 - bottom, 1e-9);
  EXPECT_FALSE(h.on_bottom);
  EXPECT_EQ(h.slack, 0.0);
  // Paid out to 1 m above the floor.
  const double to_one_metre = -5.6 - bottom - 1.0;
  h = hangSonde(v, 1.6, 0.5, 0.3, to_one_metre, *lake());
  EXPECT_NEAR(h.height, 1.0, 1e-9);
  EXPECT_FALSE(h.on_bottom);
  // 2 m more: the face rests on the floor, 1 m of slack cable, the port 0.3 m above the floor.
  h = hangSonde(v, 1.6, 0.5, 0.3, to_one_metre + 2.0, *lake());
  EXPECT_TRUE(h.on_bottom);
  EXPECT_NEAR(h.slack, 1.0, 1e-9);
  EXPECT_EQ(h.height, 0.0);
  EXPECT_NEAR(h.port.z(), bottom + 0.3, 1e-9);
}

TEST(Altimeter, RangesFromItsFaceBelowThePressurePort) {
  AltimeterConfig c;
  c.noise = 0.0;
  c.soft_bottom_depth = 1.0e4;  // hard bottom: every ping returns
  c.offset_below_sonde = 0.3;
  AltimeterModel model(c, 3);
  FaultSet faults;
  const Eigen::Vector3d port(300.0, -100.0, -20.0);
  const double bottom = lake()->bottomZ(port.x(), port.y());
  EXPECT_NEAR(model.range(port, *lake(), faults), port.z() - 0.3 - bottom, 1e-9);
}

TEST(Altimeter, SoftBottomDropsReturns) {
  AltimeterConfig c;
  c.soft_bottom_depth = 5.0;  // every grid point of the lake is deeper
  c.soft_bottom_dropout = 0.3;
  AltimeterModel model(c, 4);
  FaultSet faults;
  const Eigen::Vector3d port(300.0, -100.0, -20.0);
  int missing = 0;
  for (int i = 0; i < 2000; ++i) {
    missing += std::isnan(model.range(port, *lake(), faults)) ? 1 : 0;
  }
  EXPECT_NEAR(missing / 2000.0, 0.3, 0.04);
}

TEST(SpoolerCurrent, DropsWhenTheSondeRestsOnTheFloor) {
  SpoolerModel m = runningWinch();
  m.advanceTo(0.0);
  m.advanceTo(1.0);
  const SpoolerConfig c;
  EXPECT_NEAR(m.current(), c.idle_current + c.current_per_speed * 0.05, 1e-9);
  m.setCableLoaded(false);
  EXPECT_NEAR(m.current(), c.unloaded_current, 1e-9);
  // What the drive reports (register 0x38, 0.01 A units).
  EXPECT_EQ(feed(m, "g r0x38\r"), "v 5\r");
  m.setCableLoaded(true);
  EXPECT_GT(m.current(), c.idle_current);
}

}  // namespace
}  // namespace emulators
}  // namespace endurance_sim
