// The vehicle's energy: what the battery holds, what the hotel load and the thrusters draw, and
// what a planned mission will need. ROS-free.
//
// Thruster electrical power follows from the thrust by momentum theory (an ideal actuator disk
// needs T^1.5 / sqrt(2 rho A) of shaft power for a static thrust T through a disk of area A),
// divided by the overall propulsive efficiency (motor, drive and propeller). The planner prices a
// transit leg with the same law at the thrust that holds the planned speed against the hull's drag
// (config/vehicle.yaml's drag coefficients), so plan and meter agree.
#pragma once

#include <string>
#include <vector>

#include "endurance_common/params.h"
#include "endurance_mission/mission_plan.h"
#include "endurance_mission/vehicle_config.h"

namespace endurance_mission {

struct PowerConfig {
  double battery_wh = 6000.0;           // [Wh] usable capacity
  double reserve_wh = 600.0;            // [Wh] kept for a full spiral search and the ascent
  double hotel_w = 300.0;               // [W] computers, sensors, lights, the sonde
  double propeller_diameter = 0.2;      // [m]
  double propulsive_efficiency = 0.35;  // [-] electrical to ideal-disk power
  double water_density = 1000.0;        // [kg/m^3]
  double cast_minutes = 12.0;           // [min] one cast: ice-pick, profile, stow
};
/// The `power:` section of config/vehicle.yaml; ranges checked, field names "power/<key>".
PowerConfig readPowerConfig(endurance_common::ParamReader& vehicle);

/// [W] electrical power of one thruster producing `thrust` [N] (either direction).
double thrusterPower(const PowerConfig& c, double thrust);

/// [W] electrical power of the horizontal thrusters holding `speed` [m/s] ahead: the hull's surge
/// drag shared by the thrusters that push along the surge axis (their direction's x component).
double transitThrustPower(const PowerConfig& c, const VehicleModel& vehicle, double speed);

/// The planner's EnergyModel for a transit at `speed` (its thrust term scaled to match
/// transitThrustPower at that speed).
EnergyModel planningModel(const PowerConfig& c, const VehicleModel& vehicle, double speed);

/// Integrates the energy drawn: hotel load all the time plus every thruster's power from the
/// commanded thrusts (held until the next command; a command older than `stale_after` [s] counts
/// as thrusters off, as the vehicle's drives time out).
class EnergyMeter {
 public:
  explicit EnergyMeter(const PowerConfig& config, double stale_after = 1.0);
  void start(double t);  // energy counts from here
  void thrusters(double t, const std::vector<double>& thrust);
  void advance(double t);  // integrates up to t
  double usedWh() const { return used_j_ / 3600.0; }
  double leftWh() const { return c_.battery_wh - usedWh(); }
  double thrustPowerW() const { return thrust_w_; }
  bool started() const { return started_; }

 private:
  PowerConfig c_;
  double stale_after_;
  bool started_ = false;
  double t_ = 0.0;
  double last_command_ = -1.0;
  double thrust_w_ = 0.0;  // [W] of the last command
  double used_j_ = 0.0;
};

}  // namespace endurance_mission
