// Thrust allocation and the velocity controller, on the real vehicle model file.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "endurance_mission/thrust_allocator.h"
#include "endurance_mission/vehicle_config.h"
#include "endurance_mission/vehicle_controller.h"

using endurance_mission::loadVehicleModel;
using endurance_mission::Setpoint;
using endurance_mission::ThrustAllocator;
using endurance_mission::VehicleController;
using endurance_mission::VehicleState;
using Wrench = Eigen::Matrix<double, 6, 1>;

namespace {
endurance_mission::VehicleModel model() { return loadVehicleModel(ENDURANCE_VEHICLE_YAML); }
}  // namespace

TEST(ThrustAllocator, ReproducesAchievableWrenches) {
  const auto m = model();
  ThrustAllocator a(m.thrusters, m.max_thrust);
  ASSERT_EQ(a.size(), 6u);
  // Surge, sway, heave, pitch and yaw are all controllable by this layout (roll is passive).
  for (int axis : {0, 1, 2, 4, 5}) {
    Wrench w = Wrench::Zero();
    w[axis] = 40.0;
    const Wrench got = a.wrench(a.allocate(w));
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(got[k], w[k], 1e-6) << "axis " << axis << " k " << k;
  }
}

TEST(ThrustAllocator, SaturationKeepsWrenchDirection) {
  const auto m = model();
  ThrustAllocator a(m.thrusters, m.max_thrust);
  Wrench w;
  w << 2000.0, 500.0, 0.0, 0.0, 0.0, 100.0;
  const Eigen::VectorXd u = a.allocate(w);
  EXPECT_LE(u.cwiseAbs().maxCoeff(), m.max_thrust + 1e-9);
  const Wrench got = a.wrench(u);
  const double scale = got[0] / w[0];
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(scale, 1.0);
  EXPECT_NEAR(got[1], w[1] * scale, 1e-6);
  EXPECT_NEAR(got[5], w[5] * scale, 1e-6);
}

TEST(ThrustAllocator, RejectsNonUnitDirection) {
  auto m = model();
  m.thrusters[2].direction = {1.0, 1.0, 0.0};
  try {
    ThrustAllocator a(m.thrusters, m.max_thrust);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("aft_port"), std::string::npos) << e.what();
  }
}

TEST(VehicleConfig, BadFilesNameTheField) {
  const std::string bad = ::testing::TempDir() + "/bad_vehicle.yaml";
  {
    std::ofstream f(bad);
    f << "vehicle: {net_buoyancy: 25, quadratic_drag: [1, 2, 3], linear_drag: [0,0,0,0,0,0]}\n";
  }
  try {
    loadVehicleModel(bad);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.quadratic_drag"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("6 numbers"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadVehicleModel("/nonexistent/vehicle.yaml"), std::runtime_error);
}

// A point-mass plant with the vehicle's drag and buoyancy: the controller must hold depth and reach
// the commanded surge speed, and idle mode must leave the vertical thrusters at zero.
TEST(VehicleController, HoldsDepthAndSurgeSpeed) {
  const auto m = model();
  endurance_mission::ControllerConfig cfg;
  cfg.net_buoyancy = m.net_buoyancy;
  cfg.quadratic_drag = m.quadratic_drag;
  cfg.linear_drag = m.linear_drag;
  const ThrustAllocator alloc(m.thrusters, m.max_thrust);
  VehicleController c(cfg, alloc);
  Setpoint sp;
  sp.surge = 0.3;
  sp.depth_mode = Setpoint::DepthMode::kHold;
  sp.depth = 5.0;
  sp.heading_mode = Setpoint::HeadingMode::kHold;
  sp.heading = 0.0;
  VehicleState s;
  s.position = {0.0, 0.0, -4.0};
  const double mass = 1300.0 + 900.0, mass_z = 1300.0 + 1400.0, dt = 0.05;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4000; ++i) {
    s.linear_velocity = v;  // heading stays 0, so body = world
    const Eigen::VectorXd u = c.update(sp, s, dt);
    const Wrench w = alloc.wrench(u);
    Eigen::Vector3d f = w.head<3>();
    for (int k = 0; k < 3; ++k)
      f[k] -= m.quadratic_drag[k] * v[k] * std::abs(v[k]) + m.linear_drag[k] * v[k];
    f.z() += m.net_buoyancy;
    v.x() += f.x() / mass * dt;
    v.y() += f.y() / mass * dt;
    v.z() += f.z() / mass_z * dt;
    s.position += v * dt;
  }
  EXPECT_NEAR(v.x(), 0.3, 0.01);
  EXPECT_NEAR(-s.position.z(), 5.0, 0.05);
  EXPECT_NEAR(v.y(), 0.0, 0.01);

  sp.depth_mode = Setpoint::DepthMode::kIdle;
  sp.surge = 0.0;
  const Eigen::VectorXd u = c.update(sp, s, dt);
  EXPECT_NEAR(u[4] + u[5], 0.0, 1e-6) << "idle: no net vertical thrust";
}

TEST(VehicleController, WrapAngle) {
  EXPECT_NEAR(endurance_mission::wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(endurance_mission::wrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(endurance_mission::wrapAngle(0.1), 0.1, 1e-12);
}
