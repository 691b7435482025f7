#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "endurance_sim/simulator.h"
#include "test_helpers.h"

namespace endurance_sim {
namespace {

using test::lake;

SimConfig defaultConfig() { return SimConfig::load(test::simFile()); }
VehicleModel vehicle() { return VehicleModel::load(test::vehicleFile()); }

// Thrust vector: the same thrust on the four horizontal thrusters (pure surge with the 45-degree
// layout of vehicle.yaml) and on the two vertical ones.
std::vector<double> thrust(double horizontal, double vertical) {
  return {horizontal, horizontal, horizontal, horizontal, vertical, vertical};
}

double run(Simulator& sim, double seconds, const std::vector<double>* command = nullptr) {
  const auto n = static_cast<long>(std::lround(seconds / sim.dt()));
  for (long i = 0; i < n; ++i) {
    if (command != nullptr && i % 10 == 0) {
      sim.setThrustCommand(*command);
    }
    sim.step();
  }
  return sim.time();
}

TEST(Thrusters, AllocationMatchesGeometry) {
  const VehicleModel m = vehicle();
  const auto b = m.allocationMatrix();
  ASSERT_EQ(b.cols(), 6);
  Eigen::VectorXd t(6);
  t << 10, 10, 10, 10, 0, 0;
  const Vector6d w = b * t;
  EXPECT_NEAR(w[0], 40.0 * std::sqrt(0.5), 1e-9);  // surge
  EXPECT_NEAR(w[1], 0.0, 1e-9);
  EXPECT_NEAR(w[5], 0.0, 1e-9);  // no yaw moment
  t << 0, 0, 0, 0, 10, 10;
  const Vector6d v = b * t;
  EXPECT_NEAR(v[2], 20.0, 1e-9);
  EXPECT_NEAR(v[4], 0.0, 1e-9);  // vertical pair balanced in pitch
  // Yaw: port-aft and stbd-fwd against the other pair.
  t << -10, 10, -10, 10, 0, 0;
  const Vector6d y = b * t;
  EXPECT_NEAR(y[0], 0.0, 1e-9);
  EXPECT_NEAR(y[1], 0.0, 1e-9);
  EXPECT_NEAR(y[5], 4 * 10.0 * (0.55 * std::sqrt(0.5) * 2.0), 1e-9);
}

TEST(Thrusters, FirstOrderResponseAndSaturation) {
  const VehicleModel m = vehicle();
  ThrusterBank bank(m);
  const double dt = 0.005;
  int steps = static_cast<int>(std::lround(m.thruster_time_constant / dt));
  for (int i = 0; i < steps; ++i) {
    bank.step(thrust(100.0, 1000.0), dt);
  }
  // After one time constant: 1 - 1/e of the (saturated) command.
  EXPECT_NEAR(bank.thrust()[0], 100.0 * (1.0 - std::exp(-1.0)), 0.5);
  EXPECT_NEAR(bank.thrust()[4], m.max_thrust * (1.0 - std::exp(-1.0)), 0.5);
  EXPECT_THROW(bank.step({1.0, 2.0}, dt), std::invalid_argument);
}

TEST(Dynamics, IdleVehicleRisesAndRestsAgainstTheIceWithin60s) {
  SimConfig cfg = defaultConfig();
  cfg.initial_pose = InitialPose{5.0, 0.0, -5.0, 0.3};
  const VehicleModel m = vehicle();
  Simulator sim(lake(), m, cfg);
  double rest_time = -1.0;
  while (sim.time() < 60.0) {
    sim.step();
    const VehicleState& s = sim.state();
    const double vz = (s.orientation * s.linear_velocity).z();
    if (rest_time < 0.0 && sim.contacts().touching(Surface::kIce) && std::abs(vz) < 0.005) {
      rest_time = sim.time();
    }
  }
  ASSERT_GT(rest_time, 0.0);
  EXPECT_LT(rest_time, 60.0);
  // Top of the hull at the ice underside (penalty penetration below 1 mm), level, still.
  const VehicleState& s = sim.state();
  const double ice = -lake()->iceDraftAt(s.position.x(), s.position.y());
  EXPECT_NEAR(s.position.z() + 0.5 * m.hull_height, ice, 1e-3);
  EXPECT_LT(s.linear_velocity.norm(), 1e-3);
  EXPECT_LT(s.angular_velocity.norm(), 1e-3);
  const Eigen::Vector3d up = s.orientation * Eigen::Vector3d::UnitZ();
  EXPECT_GT(up.z(), std::cos(0.01));
  // Without jitter: one ice contact event, the pose steady over another 30 s.
  const Eigen::Vector3d p0 = s.position;
  double max_dz = 0.0;
  for (int i = 0; i < 6000; ++i) {
    sim.step();
    max_dz = std::max(max_dz, std::abs(sim.state().position.z() - p0.z()));
  }
  EXPECT_LT(max_dz, 2e-4);
  EXPECT_LT((sim.state().position - p0).head<2>().norm(), 0.01);
  EXPECT_EQ(sim.contacts().events(Surface::kIce), 1u);
  EXPECT_EQ(sim.contacts().events(Surface::kBottom), 0u);
  EXPECT_EQ(sim.contacts().events(Surface::kHoleWall), 0u);
  EXPECT_EQ(sim.contacts().events(Surface::kGlacier), 0u);
  EXPECT_TRUE(sim.contacts().touching(Surface::kIce));
  EXPECT_LT(sim.contacts().maxPenetration(), 5e-3);  // the impact at ~0.1 m/s
  EXPECT_GT(sim.lastContact().clearance[0], -1e-3);  // resting
}

TEST(Dynamics, SteadySurgeThrustReachesTheDragTerminalSpeed) {
  SimConfig cfg = defaultConfig();
  cfg.initial_pose = InitialPose{300.0, -100.0, -20.0, 0.0};
  const VehicleModel m = vehicle();
  Simulator sim(lake(), m, cfg);
  const double per_thruster = 60.0;  // [N]
  // The vertical pair cancels the net buoyancy so the motion is pure surge.
  const std::vector<double> cmd = thrust(per_thruster, -0.5 * m.net_buoyancy);
  run(sim, 60.0, &cmd);
  const double force = 4.0 * per_thruster * std::sqrt(0.5);
  const double k = m.quadratic_drag[0], c = m.linear_drag[0];
  // F = k v |v| + c v  =>  v = (-c + sqrt(c^2 + 4 k F)) / (2 k).
  const double expected = (-c + std::sqrt(c * c + 4.0 * k * force)) / (2.0 * k);
  EXPECT_NEAR(sim.state().linear_velocity.x(), expected, 1e-3 * expected);
  EXPECT_NEAR(sim.state().linear_velocity.y(), 0.0, 1e-6);
  EXPECT_NEAR(sim.state().linear_velocity.z(), 0.0, 1e-3);
  EXPECT_NEAR(sim.state().position.z(), -20.0, 0.05);
  EXPECT_GT(sim.state().position.x(), 300.0 + 0.8 * 60.0 * expected);

  // Reversed thrust: the same terminal speed astern.
  const std::vector<double> astern = thrust(-per_thruster, -0.5 * m.net_buoyancy);
  run(sim, 60.0, &astern);
  EXPECT_NEAR(sim.state().linear_velocity.x(), -expected, 1e-3 * expected);
}

TEST(Dynamics, StaleCommandsStopTheThrusters) {
  SimConfig cfg = defaultConfig();
  cfg.initial_pose = InitialPose{300.0, -100.0, -20.0, 0.0};
  Simulator sim(lake(), vehicle(), cfg);
  EXPECT_FALSE(sim.setThrustCommand({1.0, 2.0, 3.0}));  // wrong size: ignored
  ASSERT_TRUE(sim.setThrustCommand(thrust(100.0, 0.0)));
  run(sim, 0.4);
  EXPECT_FALSE(sim.commandStale());
  EXPECT_GT(sim.thrust()[0], 90.0);
  run(sim, 0.2);
  EXPECT_TRUE(sim.commandStale());
  run(sim, 2.0);
  EXPECT_LT(std::abs(sim.thrust()[0]), 0.1);
}

TEST(Dynamics, RestoringMomentRightsATiltedVehicle) {
  SimConfig cfg = defaultConfig();
  cfg.initial_pose = InitialPose{300.0, -100.0, -20.0, 0.0};
  Simulator sim(lake(), vehicle(), cfg);
  VehicleState s = sim.state();
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  sim.reset(s);
  run(sim, 60.0);
  const Eigen::Vector3d up = sim.state().orientation * Eigen::Vector3d::UnitZ();
  EXPECT_GT(up.z(), std::cos(0.01));
}

TEST(Dynamics, LongRunWithVaryingThrustStaysFinite) {
  SimConfig cfg = defaultConfig();
  cfg.initial_pose = InitialPose{0.0, 0.0, -30.0, 0.0};
  const VehicleModel m = vehicle();
  Simulator sim(lake(), m, cfg);
  // A deterministic sequence of full-range commands, changing every 2 s, for 30 min of sim time,
  // so the vehicle hits the ice, the bottom and wanders in every direction.
  unsigned lcg = 12345u;
  auto next = [&lcg]() {
    lcg = lcg * 1664525u + 1013904223u;
    return static_cast<double>(lcg >> 8) / static_cast<double>(1u << 24) * 2.0 - 1.0;
  };
  std::vector<double> cmd(6, 0.0);
  double max_speed = 0.0;
  const int steps_per_change = static_cast<int>(2.0 / sim.dt());
  for (int k = 0; k < 900; ++k) {
    for (double& c : cmd) {
      c = m.max_thrust * next();
    }
    for (int i = 0; i < steps_per_change; ++i) {
      if (i % 20 == 0) {
        sim.setThrustCommand(cmd);
      }
      ASSERT_NO_THROW(sim.step());
    }
    ASSERT_TRUE(sim.state().isFinite());
    max_speed = std::max(max_speed, sim.state().linear_velocity.norm());
  }
  EXPECT_NEAR(sim.state().orientation.norm(), 1.0, 1e-9);
  EXPECT_LT(max_speed, 1.5);                         // drag-limited, ~0.5 m/s full thrust
  EXPECT_LT(sim.contacts().maxPenetration(), 0.02);  // contacts hold under full thrust
  // Inside the lake: not through the ice or the bottom.
  const Eigen::Vector3d p = sim.state().position;
  EXPECT_LT(p.z(), 0.0);
  EXPECT_GT(p.z(), -lake()->depthAt(p.x(), p.y()) - 0.05);
}

TEST(Contacts, BottomEventIsCountedOncePerTouch) {
  SimConfig cfg = defaultConfig();
  const double depth = lake()->depthAt(300.0, -100.0);
  cfg.initial_pose = InitialPose{300.0, -100.0, -depth + 2.0, 0.0};
  const VehicleModel m = vehicle();
  Simulator sim(lake(), m, cfg);
  const std::vector<double> down = thrust(0.0, -m.max_thrust);
  run(sim, 20.0, &down);
  EXPECT_TRUE(sim.contacts().touching(Surface::kBottom));
  EXPECT_EQ(sim.contacts().events(Surface::kBottom), 1u);
  EXPECT_NEAR(sim.state().position.z() - 0.5 * m.hull_height, -depth, 0.05);
  // Pushing down: the hull rests on the bottom, penetration of a few mm at most (the impact at
  // ~0.4 m/s goes a little deeper).
  EXPECT_GT(sim.lastContact().clearance[static_cast<std::size_t>(Surface::kBottom)], -2e-3);
  EXPECT_LT(sim.contacts().maxPenetration(), 0.03);
  // Lift off, come back: a second event.
  const std::vector<double> up = thrust(0.0, m.max_thrust);
  run(sim, 5.0, &up);
  EXPECT_FALSE(sim.contacts().touching(Surface::kBottom));
  run(sim, 20.0, &down);
  EXPECT_EQ(sim.contacts().events(Surface::kBottom), 2u);
  EXPECT_EQ(sim.contacts().events(Surface::kIce), 0u);
}

TEST(Contacts, GlacierFaceStopsTheVehicle) {
  SimConfig cfg = defaultConfig();
  cfg.initial_pose = InitialPose{-1225.0, -60.0, -8.0, M_PI};  // facing west, 15 m off the face
  const VehicleModel m = vehicle();
  Simulator sim(lake(), m, cfg);
  const std::vector<double> west = thrust(m.max_thrust, -0.5 * m.net_buoyancy);
  run(sim, 90.0, &west);
  const Eigen::Vector3d p = sim.state().position;
  EXPECT_EQ(sim.contacts().events(Surface::kGlacier), 1u);
  EXPECT_TRUE(sim.contacts().touching(Surface::kGlacier));
  EXPECT_NEAR(lake()->glacierSignedDistance(p.x(), p.y()), m.hull_radius, 0.02);
  EXPECT_LT(std::abs(sim.state().linear_velocity.x()), 0.01);
}

TEST(Contacts, CentredVehicleRisesUpTheHoleWithoutTouchingTheWall) {
  SimConfig cfg = defaultConfig();
  cfg.initial_pose = InitialPose{0.0, 0.0, -6.0, 0.0};
  const VehicleModel m = vehicle();
  Simulator sim(lake(), m, cfg);
  // Rises at ~0.1 m/s, then bobs at the water line (buoyancy changes by (W + B) / hull_height
  // per metre of emergence) until drag settles it.
  run(sim, 240.0);
  const double weight = m.mass * lake()->gravity();
  const double fraction = weight / (weight + m.net_buoyancy);  // submerged at equilibrium
  EXPECT_NEAR(sim.state().position.z(), 0.5 * m.hull_height - fraction * m.hull_height, 0.02);
  EXPECT_LT(std::abs(sim.state().linear_velocity.z()), 0.02);
  EXPECT_EQ(sim.contacts().events(Surface::kHoleWall), 0u);
  EXPECT_EQ(sim.contacts().events(Surface::kIce), 0u);
  // Push sideways inside the hole: the wall stops it.
  const std::vector<double> sideways = {50.0, -50.0, -50.0, 50.0, 0.0, 0.0};
  run(sim, 20.0, &sideways);
  EXPECT_GE(sim.contacts().events(Surface::kHoleWall), 1u);
  EXPECT_TRUE(sim.contacts().touching(Surface::kHoleWall));
  const Eigen::Vector3d p = sim.state().position;
  EXPECT_NEAR(p.head<2>().norm(), lake()->holeRadius() - m.hull_radius, 0.01);
}

TEST(Contacts, OffCentreVehicleCatchesOnTheIceLip) {
  SimConfig cfg = defaultConfig();
  cfg.initial_pose = InitialPose{0.4, 0.0, -6.0, 0.0};
  const VehicleModel m = vehicle();
  Simulator sim(lake(), m, cfg);
  run(sim, 60.0);
  // The top rim outside the hole catches on the ice underside (it may bounce once on the lip
  // while it tilts and slides): the vehicle stays under the ice.
  EXPECT_GE(sim.contacts().events(Surface::kIce), 1u);
  EXPECT_LE(sim.contacts().events(Surface::kIce), 3u);
  EXPECT_TRUE(sim.contacts().touching(Surface::kIce));
  EXPECT_EQ(sim.contacts().events(Surface::kHoleWall), 0u);
  EXPECT_LT(sim.state().position.z() + 0.5 * m.hull_height, -lake()->iceDraftAt(0.4, 0.0) + 0.01);
}

}  // namespace
}  // namespace endurance_sim
