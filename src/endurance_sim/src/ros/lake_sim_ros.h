#pragma once

#include <endurance_msgs/ThrusterCommand.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <topic_tools/shape_shifter.h>

#include <memory>
#include <string>
#include <vector>

#include "endurance_common/params.h"
#include "endurance_sim/lag_pacer.h"
#include "endurance_sim/lake_world.h"
#include "endurance_sim/simulator.h"

namespace endurance_sim {

// ROS wrapper of the Simulator: owns the clock. Each physics step advances sim time by a fixed
// dt and publishes /clock; the loop is paced against the wall clock by real_time_factor (0 = as
// fast as the CPU allows) and held back by the paced consumers (LagPacer: ~pace/topics,
// ~pace/max_lag, ~pace/stale_after), so that above real time the software under test never falls
// further behind the simulated world than it would on the vehicle. Not a nodelet on purpose: it must run its own loop, and it is the
// time source of every other node (they run with /use_sim_time).
class LakeSimRos {
 public:
  LakeSimRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

  // Reads and validates the parameters and files; on error logs a fatal message naming the
  // parameter or file/field and the allowed range (and an ERROR diagnostic), and returns false.
  bool init();
  // Steps until ros::ok() turns false.
  void run();

 private:
  void onThrusterCommand(const endurance_msgs::ThrusterCommand::ConstPtr& msg);
  void publishGroundTruth(const ros::Time& stamp);
  void publishContacts(const ros::Time& stamp);
  void publishWorldMarkers();
  void readParameters(endurance_common::ParamReader& params, SimConfig& config);
  void readPacing(endurance_common::ParamReader& params);
  void onPacedMessage(std::size_t consumer, const topic_tools::ShapeShifter& m);
  // Holds the sim time until every live paced consumer is within its max_lag of the next step.
  void waitForConsumers();
  void logPacing(double wall_elapsed, double sim_elapsed) const;
  static double wallSeconds();

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  ros::Publisher clock_pub_;
  ros::Publisher ground_truth_pub_;
  ros::Publisher contacts_pub_;
  ros::Publisher markers_pub_;
  ros::Subscriber command_sub_;
  std::vector<ros::Subscriber> pace_subs_;
  std::unique_ptr<LagPacer> pacer_;
  double held_wall_ = 0.0;  // [s] wall clock spent waiting for paced consumers
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;

  std::shared_ptr<const LakeWorld> world_;
  std::unique_ptr<Simulator> sim_;
  SimConfig config_;
  std::string map_frame_ = "map";
  std::string base_frame_ = "base_link";
  bool publish_tf_ = false;
  double marker_cell_ = 25.0;      // [m] decimation of the bottom and ice meshes
  double near_ice_radius_ = 60.0;  // [m] clear ice drawn around the hole
  double start_delay_ = 2.0;       // [s] wall time held at the initial sim time before stepping
  std::uint64_t ground_truth_every_ = 4;  // physics steps between publications
  std::uint64_t contacts_every_ = 20;
};

}  // namespace endurance_sim
