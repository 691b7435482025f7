#include "endurance_sim/vehicle_model.h"

#include <Eigen/Geometry>

#include "endurance_sim/yaml_field.h"

namespace endurance_sim {

namespace {

Vector6d toVector6(const std::vector<double>& v) {
  Vector6d out;
  for (int i = 0; i < 6; ++i) {
    out[i] = v[static_cast<std::size_t>(i)];
  }
  return out;
}

}  // namespace

VehicleModel VehicleModel::load(const std::string& path) {
  const YamlField root = YamlField::loadFile(path);
  const YamlField v = root["vehicle"];
  if (!v.isMap()) {
    v.fail("a mapping with the hull, mass, buoyancy, inertia and drag parameters");
  }
  VehicleModel m;
  m.hull_radius = v["hull_radius"].asDouble(0.05, 10.0, "m");
  m.hull_height = v["hull_height"].asDouble(0.05, 20.0, "m");
  m.mass = v["mass"].asDouble(1.0, 1.0e6, "kg");
  m.net_buoyancy = v["net_buoyancy"].asDouble(-1.0e4, 1.0e4, "N");
  m.centre_of_buoyancy = v["centre_of_buoyancy"].asVector3(-10.0, 10.0, "m");
  m.centre_of_gravity = v["centre_of_gravity"].asVector3(-10.0, 10.0, "m");
  m.inertia = v["inertia_diag"].asVector3(1e-3, 1.0e7, "kg m^2");
  m.added_mass = toVector6(v["added_mass"].asDoubles(6, 0.0, 1.0e7, "kg | kg m^2"));
  m.quadratic_drag = toVector6(v["quadratic_drag"].asDoubles(6, 0.0, 1.0e7, "N s^2/m^2"));
  m.linear_drag = toVector6(v["linear_drag"].asDoubles(6, 0.0, 1.0e7, "N s/m"));

  const YamlField t = root["thrusters"];
  if (!t.isMap()) {
    t.fail("a mapping with 'max_thrust', 'time_constant' and 'units'");
  }
  m.max_thrust = t["max_thrust"].asDouble(0.1, 1.0e5, "N");
  m.thruster_time_constant = t["time_constant"].asDouble(0.0, 10.0, "s");
  const YamlField units = t["units"];
  const std::size_t n = units.sequenceSize(1, 64, "a sequence of 1 to 64 thrusters");
  for (std::size_t i = 0; i < n; ++i) {
    Thruster th;
    th.name = units[i]["name"].asString();
    th.position = units[i]["position"].asVector3(-20.0, 20.0, "m");
    th.direction = units[i]["direction"].asVector3(-1.0, 1.0, "");
    if (std::abs(th.direction.norm() - 1.0) > 1e-3) {
      units[i]["direction"].fail("a unit vector (norm 1 within 1e-3)");
    }
    th.direction.normalize();
    m.thrusters.push_back(th);
  }
  return m;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> VehicleModel::allocationMatrix() const {
  Eigen::Matrix<double, 6, Eigen::Dynamic> b(6, static_cast<int>(thrusters.size()));
  for (std::size_t i = 0; i < thrusters.size(); ++i) {
    const Thruster& th = thrusters[i];
    b.block<3, 1>(0, static_cast<int>(i)) = th.direction;
    b.block<3, 1>(3, static_cast<int>(i)) = th.position.cross(th.direction);
  }
  return b;
}

Vector6d VehicleModel::totalMass() const {
  Vector6d m;
  m << mass, mass, mass, inertia.x(), inertia.y(), inertia.z();
  return m + added_mass;
}

}  // namespace endurance_sim
