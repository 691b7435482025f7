#include "endurance_mission/energy.h"

#include <algorithm>
#include <cmath>

namespace endurance_mission {

PowerConfig readPowerConfig(endurance_common::ParamReader& v) {
  using endurance_common::Range;
  PowerConfig c;
  c.battery_wh = v.number("power/battery_wh", c.battery_wh, Range::aboveTo(0.0, 1e6), "Wh");
  c.reserve_wh = v.number("power/reserve_wh", c.reserve_wh, Range::closed(0.0, 1e6), "Wh");
  c.hotel_w = v.number("power/hotel_w", c.hotel_w, Range::closed(0.0, 1e5), "W");
  c.propeller_diameter =
      v.number("power/propeller_diameter", c.propeller_diameter, Range::aboveTo(0.0, 5.0), "m");
  c.propulsive_efficiency =
      v.number("power/propulsive_efficiency", c.propulsive_efficiency, Range::aboveTo(0.0, 1.0));
  c.water_density =
      v.number("power/water_density", c.water_density, Range::closed(900.0, 1100.0), "kg/m^3");
  c.cast_minutes = v.number("power/cast_minutes", c.cast_minutes, Range::closed(0.0, 600.0), "min");
  if (c.reserve_wh >= c.battery_wh) {
    throw endurance_common::ParamError(
        "power/reserve_wh", "power/reserve_wh = " + endurance_common::formatNumber(c.reserve_wh) +
                                " Wh must be below power/battery_wh = " +
                                endurance_common::formatNumber(c.battery_wh) + " Wh");
  }
  return c;
}

double thrusterPower(const PowerConfig& c, double thrust) {
  const double area = M_PI * 0.25 * c.propeller_diameter * c.propeller_diameter;
  return std::pow(std::fabs(thrust), 1.5) /
         (std::sqrt(2.0 * c.water_density * area) * c.propulsive_efficiency);
}

double transitThrustPower(const PowerConfig& c, const VehicleModel& vehicle, double speed) {
  const double drag = vehicle.quadratic_drag[0] * speed * speed + vehicle.linear_drag[0] * speed;
  // Equal thrust T on every thruster with a surge component x_i: T * sum(x_i) = drag.
  double share = 0.0;
  int pushing = 0;
  for (const Thruster& t : vehicle.thrusters) {
    const double x = std::fabs(t.direction.x());
    if (x > 1e-6) {
      share += x;
      ++pushing;
    }
  }
  if (share <= 0.0) return 0.0;
  return pushing * thrusterPower(c, drag / share);
}

EnergyModel planningModel(const PowerConfig& c, const VehicleModel& vehicle, double speed) {
  EnergyModel m;
  m.battery_wh = c.battery_wh;
  m.reserve_wh = c.reserve_wh;
  m.hotel_w = c.hotel_w;
  m.cast_minutes = c.cast_minutes;
  m.thrust_w_at_1ms = speed > 0.0 ? transitThrustPower(c, vehicle, speed) / std::pow(speed, 3) : 0.0;
  return m;
}

EnergyMeter::EnergyMeter(const PowerConfig& config, double stale_after)
    : c_(config), stale_after_(stale_after) {}

void EnergyMeter::start(double t) {
  started_ = true;
  t_ = t;
  used_j_ = 0.0;
}

void EnergyMeter::advance(double t) {
  if (!started_ || t <= t_) return;
  const double fresh_until = last_command_ < 0.0 ? t_ : std::max(t_, last_command_ + stale_after_);
  const double thrust_s = std::max(0.0, std::min(t, fresh_until) - t_);
  used_j_ += c_.hotel_w * (t - t_) + thrust_w_ * thrust_s;
  t_ = t;
}

void EnergyMeter::thrusters(double t, const std::vector<double>& thrust) {
  advance(t);
  double w = 0.0;
  for (double f : thrust) {
    if (std::isfinite(f)) w += thrusterPower(c_, f);
  }
  thrust_w_ = w;
  last_command_ = t;
}

}  // namespace endurance_mission
