#pragma once
// Loads config/vehicle.yaml (thruster geometry, drag, buoyancy) for the controller. Throws
// std::runtime_error whose message names the file, the field and the expected form.
#include <string>
#include <vector>

#include "endurance_mission/thrust_allocator.h"
#include "endurance_mission/vehicle_controller.h"

namespace endurance_mission {

struct VehicleModel {
  std::vector<Thruster> thrusters;
  double max_thrust = 0.0;    // [N]
  double net_buoyancy = 0.0;  // [N]
  Eigen::Matrix<double, 6, 1> quadratic_drag = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> linear_drag = Eigen::Matrix<double, 6, 1>::Zero();
};

VehicleModel loadVehicleModel(const std::string& path);

}  // namespace endurance_mission
