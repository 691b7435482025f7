// The energy model: momentum-theory thruster power, the planner's transit price, the meter.
#include <gtest/gtest.h>

#include <cmath>

#include "endurance_common/params.h"
#include "endurance_mission/energy.h"

using endurance_mission::EnergyMeter;
using endurance_mission::PowerConfig;

namespace {

endurance_mission::VehicleModel fourVectoredThrusters() {
  endurance_mission::VehicleModel v;
  const double c = std::sqrt(0.5);
  for (int i = 0; i < 4; ++i) {
    endurance_mission::Thruster t;
    t.direction = Eigen::Vector3d(c, (i % 2 ? c : -c), 0.0);
    v.thrusters.push_back(t);
  }
  endurance_mission::Thruster up;
  up.direction = Eigen::Vector3d::UnitZ();
  v.thrusters.push_back(up);
  v.quadratic_drag[0] = 1400.0;
  v.linear_drag[0] = 60.0;
  return v;
}

}  // namespace

TEST(Energy, ThrusterPowerFollowsMomentumTheory) {
  PowerConfig c;
  c.propeller_diameter = 0.2;
  c.propulsive_efficiency = 0.5;
  // P = T^1.5 / (eta sqrt(2 rho A)); A = pi 0.01 m^2.
  const double expected = std::pow(100.0, 1.5) / (0.5 * std::sqrt(2.0 * 1000.0 * M_PI * 0.01));
  EXPECT_NEAR(endurance_mission::thrusterPower(c, 100.0), expected, 1e-9);
  EXPECT_NEAR(endurance_mission::thrusterPower(c, -100.0), expected, 1e-9);  // either direction
  EXPECT_DOUBLE_EQ(endurance_mission::thrusterPower(c, 0.0), 0.0);
}

TEST(Energy, TransitPowerHoldsTheDragWithEveryPushingThruster) {
  PowerConfig c;
  const auto v = fourVectoredThrusters();
  const double speed = 0.4;
  const double drag = 1400.0 * speed * speed + 60.0 * speed;  // 248 N
  const double each = drag / (4.0 * std::sqrt(0.5));           // the vertical one adds nothing
  EXPECT_NEAR(endurance_mission::transitThrustPower(c, v, speed),
              4.0 * endurance_mission::thrusterPower(c, each), 1e-9);
  // The planner's cubic law is matched at the planned speed.
  const auto m = endurance_mission::planningModel(c, v, speed);
  EXPECT_NEAR(m.thrust_w_at_1ms * std::pow(speed, 3),
              endurance_mission::transitThrustPower(c, v, speed), 1e-9);
}

TEST(Energy, MeterIntegratesHotelAndThrustAndDropsStaleCommands) {
  PowerConfig c;
  c.hotel_w = 360.0;
  EnergyMeter meter(c, 1.0);
  meter.start(0.0);
  meter.advance(10.0);  // hotel only: 3600 J = 1 Wh
  EXPECT_NEAR(meter.usedWh(), 1.0, 1e-12);
  const double w = endurance_mission::thrusterPower(c, 50.0) * 2.0;
  meter.thrusters(10.0, {50.0, -50.0, 0.0});
  meter.advance(10.5);
  EXPECT_NEAR(meter.usedWh(), 1.0 + (360.0 * 0.5 + w * 0.5) / 3600.0, 1e-9);
  // No command after 10.0: thrust counts until 11.0 only (the drives time out).
  meter.advance(20.0);
  EXPECT_NEAR(meter.usedWh(), 1.0 + (360.0 * 10.0 + w * 1.0) / 3600.0, 1e-9);
  EXPECT_NEAR(meter.leftWh(), c.battery_wh - meter.usedWh(), 1e-9);
}

TEST(Energy, PowerConfigRefusesAReserveAboveTheBattery) {
  using endurance_common::ParamValue;
  ParamValue power = ParamValue::map({{"battery_wh", ParamValue::real(500.0)},
                                      {"reserve_wh", ParamValue::real(600.0)}});
  endurance_common::ParamReader r(ParamValue::map({{"power", power}}), "vehicle.yaml: ");
  try {
    endurance_mission::readPowerConfig(r);
    FAIL() << "accepted a reserve above the battery";
  } catch (const endurance_common::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("power/reserve_wh"), std::string::npos) << e.what();
  }
  ParamValue bad = ParamValue::map({{"hotel_w", ParamValue::real(-1.0)}});
  endurance_common::ParamReader r2(ParamValue::map({{"power", bad}}), "vehicle.yaml: ");
  EXPECT_THROW(endurance_mission::readPowerConfig(r2), endurance_common::ParamError);
}
