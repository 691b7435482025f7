#include "endurance_sim/simulator.h"

#include <cmath>
#include <stdexcept>

#include "endurance_common/params.h"
#include "endurance_sim/yaml_field.h"

namespace endurance_sim {

namespace {

// endurance_common's range check, as a ConfigError naming the source and the field.
void checkRange(const std::string& source, const std::string& field, double value, double min,
                double max, const std::string& unit, const std::string& note = "") {
  try {
    endurance_common::checkRange("'" + field + "'", value, min, max, unit);
  } catch (const endurance_common::ParamError& e) {
    throw ConfigError(source + ": field " + e.what() + note);
  }
}

}  // namespace

SimConfig SimConfig::load(const std::string& path) {
  const YamlField root = YamlField::loadFile(path);
  SimConfig c;
  c.physics_rate = root["physics_rate"].asDouble(100.0, 2000.0, "Hz", c.physics_rate);
  c.real_time_factor = root["real_time_factor"].asDouble(0.0, 100.0, "", c.real_time_factor);
  c.ground_truth_rate = root["ground_truth_rate"].asDouble(1.0, 2000.0, "Hz", c.ground_truth_rate);
  c.contacts_rate = root["contacts_rate"].asDouble(0.1, 2000.0, "Hz", c.contacts_rate);
  c.command_timeout = root["command_timeout"].asDouble(0.01, 10.0, "s", c.command_timeout);
  const YamlField pose = root["initial_pose"];
  if (pose.exists()) {
    if (!pose.isMap()) {
      pose.fail("a mapping {x, y, z, yaw}");
    }
    c.initial_pose.x = pose["x"].asDouble(-1.0e5, 1.0e5, "m");
    c.initial_pose.y = pose["y"].asDouble(-1.0e5, 1.0e5, "m");
    c.initial_pose.z = pose["z"].asDouble(-12000.0, 100.0, "m");
    c.initial_pose.yaw = pose["yaw"].asDouble(-2 * M_PI, 2 * M_PI, "rad", 0.0);
  }
  const YamlField contact = root["contact"];
  if (contact.exists()) {
    if (!contact.isMap()) {
      contact.fail("a mapping {stiffness, damping_ratio, friction, slip_velocity, release_gap}");
    }
    ContactParams& p = c.contact;
    p.stiffness = contact["stiffness"].asDouble(1.0e4, 1.0e7, "N/m", p.stiffness);
    p.damping_ratio = contact["damping_ratio"].asDouble(0.0, 10.0, "", p.damping_ratio);
    p.friction = contact["friction"].asDouble(0.0, 2.0, "", p.friction);
    p.slip_velocity = contact["slip_velocity"].asDouble(1e-4, 1.0, "m/s", p.slip_velocity);
    p.release_gap = contact["release_gap"].asDouble(0.0, 1.0, "m", p.release_gap);
  }
  c.validate(path);
  return c;
}

void SimConfig::validate(const std::string& source) const {
  checkRange(source, "physics_rate", physics_rate, 100.0, 2000.0, "Hz");
  checkRange(source, "real_time_factor", real_time_factor, 0.0, 100.0, "",
             " (0 = as fast as possible)");
  checkRange(source, "ground_truth_rate", ground_truth_rate, 1.0, physics_rate, "Hz",
             " (at most physics_rate)");
  checkRange(source, "contacts_rate", contacts_rate, 0.1, physics_rate, "Hz",
             " (at most physics_rate)");
  checkRange(source, "command_timeout", command_timeout, 0.01, 10.0, "s");
  checkRange(source, "contact.stiffness", contact.stiffness, 1.0e4, 1.0e7, "N/m");
  checkRange(source, "contact.damping_ratio", contact.damping_ratio, 0.0, 10.0, "");
  checkRange(source, "contact.friction", contact.friction, 0.0, 2.0, "");
  checkRange(source, "contact.slip_velocity", contact.slip_velocity, 1e-4, 1.0, "m/s");
  checkRange(source, "contact.release_gap", contact.release_gap, 0.0, 1.0, "m");
}

Simulator::Simulator(std::shared_ptr<const LakeWorld> world, const VehicleModel& model,
                     const SimConfig& config)
    : world_(std::move(world)),
      dynamics_(model, world_->gravity()),
      thrusters_(model),
      contact_model_(model, config.contact),
      counter_(config.contact.release_gap),
      dt_(1.0 / config.physics_rate),
      command_timeout_(config.command_timeout),
      command_(model.thrusters.size(), 0.0),
      zero_command_(model.thrusters.size(), 0.0) {
  const double dt_max = contact_model_.maxStableTimeStep(model);
  if (dt_ > dt_max) {
    throw ConfigError(
        "physics_rate " + std::to_string(config.physics_rate) +
        " Hz is too low for contact.stiffness " + std::to_string(config.contact.stiffness) +
        " N/m and damping_ratio " + std::to_string(config.contact.damping_ratio) +
        ": expected physics_rate >= " + std::to_string(1.0 / dt_max) + " Hz or a softer contact");
  }
  reset(stateFromPose(config.initial_pose));
}

VehicleState Simulator::stateFromPose(const InitialPose& pose) {
  VehicleState s;
  s.position = Eigen::Vector3d(pose.x, pose.y, pose.z);
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()));
  return s;
}

void Simulator::reset(const VehicleState& state) {
  state_ = state;
  thrusters_.reset();
  last_contact_ = contact_model_.compute(*world_, state_);
}

bool Simulator::setThrustCommand(const std::vector<double>& thrust) {
  if (thrust.size() != command_.size()) {
    return false;
  }
  command_ = thrust;
  command_time_ = time_;
  return true;
}

bool Simulator::commandStale() const { return time_ - command_time_ > command_timeout_; }

void Simulator::step() {
  thrusters_.step(commandStale() ? zero_command_ : command_, dt_);
  last_contact_ = contact_model_.compute(*world_, state_);
  counter_.update(last_contact_);
  dynamics_.step(state_, thrusters_.wrench() + last_contact_.wrench, dt_);
  if (!state_.isFinite()) {
    throw std::runtime_error("endurance_sim: the vehicle state became non-finite at t = " +
                             std::to_string(time_) + " s");
  }
  time_ += dt_;
  ++steps_;
}

}  // namespace endurance_sim
