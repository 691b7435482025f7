#include "endurance_mission/vehicle_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

#include "endurance_common/params.h"

namespace endurance_mission {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& field, const std::string& what) {
  throw std::runtime_error(path + ": field '" + field + "': " + what);
}

YAML::Node need(const YAML::Node& parent, const std::string& key, const std::string& path,
                const std::string& field) {
  if (!parent.IsMap() || !parent[key]) fail(path, field, "missing");
  return parent[key];
}

double number(const YAML::Node& n, const std::string& path, const std::string& field) {
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) fail(path, field, "expected a finite number");
    return v;
  } catch (const YAML::Exception&) {
    fail(path, field, "expected a number");
  }
}

Eigen::VectorXd vector(const YAML::Node& n, std::size_t size, const std::string& path,
                       const std::string& field) {
  if (!n.IsSequence() || n.size() != size)
    fail(path, field, "expected a list of " + std::to_string(size) + " numbers");
  Eigen::VectorXd v(static_cast<Eigen::Index>(size));
  for (std::size_t i = 0; i < size; ++i)
    v[static_cast<Eigen::Index>(i)] = number(n[i], path, field + "[" + std::to_string(i) + "]");
  return v;
}

}  // namespace

VehicleModel loadVehicleModel(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the vehicle model file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": not valid YAML: " + e.what());
  }
  VehicleModel m;
  const YAML::Node veh = need(root, "vehicle", path, "vehicle");
  m.net_buoyancy =
      number(need(veh, "net_buoyancy", path, "vehicle.net_buoyancy"), path, "vehicle.net_buoyancy");
  m.quadratic_drag = vector(need(veh, "quadratic_drag", path, "vehicle.quadratic_drag"), 6, path,
                            "vehicle.quadratic_drag");
  m.linear_drag =
      vector(need(veh, "linear_drag", path, "vehicle.linear_drag"), 6, path, "vehicle.linear_drag");
  const YAML::Node thr = need(root, "thrusters", path, "thrusters");
  m.max_thrust =
      number(need(thr, "max_thrust", path, "thrusters.max_thrust"), path, "thrusters.max_thrust");
  try {
    endurance_common::checkRange("thrusters.max_thrust", m.max_thrust,
                                 endurance_common::Range::positive(), "N");
  } catch (const endurance_common::ParamError& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const YAML::Node units = need(thr, "units", path, "thrusters.units");
  if (!units.IsSequence() || units.size() == 0)
    fail(path, "thrusters.units", "expected a non-empty list of {name, position, direction}");
  for (std::size_t i = 0; i < units.size(); ++i) {
    const std::string f = "thrusters.units[" + std::to_string(i) + "]";
    Thruster t;
    try {
      t.name = need(units[i], "name", path, f + ".name").as<std::string>();
    } catch (const YAML::Exception&) {
      fail(path, f + ".name", "expected a string");
    }
    t.position =
        vector(need(units[i], "position", path, f + ".position"), 3, path, f + ".position");
    t.direction =
        vector(need(units[i], "direction", path, f + ".direction"), 3, path, f + ".direction");
    if (std::abs(t.direction.norm() - 1.0) > 1e-3)
      fail(path, f + ".direction", "expected a unit vector");
    m.thrusters.push_back(t);
  }
  return m;
}

}  // namespace endurance_mission
