#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "endurance_sim/contact_model.h"
#include "endurance_sim/lake_world.h"
#include "endurance_sim/vehicle_dynamics.h"
#include "endurance_sim/vehicle_model.h"

namespace endurance_sim {

struct InitialPose {
  double x = 5.0;    // [m] map
  double y = 0.0;    // [m] map
  double z = -5.0;   // [m] map (depth 5 m)
  double yaw = 0.0;  // [rad] from east, counter-clockwise
};

// config/sim.yaml: rates, initial pose and contact parameters (the world and vehicle files are
// given separately).
struct SimConfig {
  double physics_rate = 200.0;      // [Hz]
  double real_time_factor = 1.0;    // 0 = as fast as possible
  double ground_truth_rate = 50.0;  // [Hz] sim time
  double contacts_rate = 10.0;      // [Hz] sim time
  double command_timeout = 0.5;     // [s] sim time
  InitialPose initial_pose;
  ContactParams contact;

  // Loads and validates; throws ConfigError naming the file, the field and the allowed range.
  static SimConfig load(const std::string& path);
  // Checks the ranges of every field (also after overrides); throws ConfigError naming `source`.
  void validate(const std::string& source) const;
};

// The whole simulated vehicle in the lake, stepped at a fixed dt; ROS-free so the physics is
// tested without a roscore and the node only adds topics and the clock.
class Simulator {
 public:
  Simulator(std::shared_ptr<const LakeWorld> world, const VehicleModel& model,
            const SimConfig& config);

  // Sets the commanded thrusts [N], order of vehicle.yaml; returns false (and ignores the
  // command) when the size does not match. The command is held until command_timeout of sim
  // time has passed, then the thrusters are commanded to zero.
  bool setThrustCommand(const std::vector<double>& thrust);
  void step();

  void reset(const VehicleState& state);
  static VehicleState stateFromPose(const InitialPose& pose);

  double time() const { return time_; }  // [s] sim time since start
  double dt() const { return dt_; }      // [s]
  std::uint64_t steps() const { return steps_; }
  const VehicleState& state() const { return state_; }
  const std::vector<double>& thrust() const { return thrusters_.thrust(); }  // [N] actual
  bool commandStale() const;
  const ContactResult& lastContact() const { return last_contact_; }
  const ContactCounter& contacts() const { return counter_; }
  const LakeWorld& world() const { return *world_; }
  const VehicleModel& model() const { return dynamics_.model(); }

 private:
  std::shared_ptr<const LakeWorld> world_;
  VehicleDynamics dynamics_;
  ThrusterBank thrusters_;
  ContactModel contact_model_;
  ContactCounter counter_;
  ContactResult last_contact_;
  VehicleState state_;
  double dt_;
  double command_timeout_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::vector<double> command_;
  std::vector<double> zero_command_;
  double command_time_ = -1.0e9;
};

}  // namespace endurance_sim
