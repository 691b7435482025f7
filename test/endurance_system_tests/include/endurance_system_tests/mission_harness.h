// A whole mission in one process, in lock step and as fast as the CPU allows: the simulator's
// dynamics, the device emulators' error models encoding the real protocol bytes (MIP, PD0,
// Paroscientific, $PSIMSSB), the drivers' parsers and record -> message conversions, the
// navigation filter (USBL-aided, and a DR-only twin on the same data), waypoint guidance and the
// vehicle controller closing the loop on the aided estimate. What it leaves out of the ROS system
// is only transport and scheduling (sockets, threads, topics), so it measures the navigation over
// hundreds of kilometre-long missions where the ROS system runs at a few times real time.
#pragma once

#include <Eigen/Core>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "endurance_mission/vehicle_config.h"
#include "endurance_mission/waypoint_follower.h"
#include "endurance_nav/nav_filter.h"
#include "endurance_nav/ros_interface.h"
#include "endurance_sim/emulators/device_models.h"
#include "endurance_sim/lake_world.h"
#include "endurance_sim/simulator.h"
#include "endurance_sim/vehicle_model.h"

namespace endurance_system_tests {

struct MissionSpec {
  std::vector<endurance_mission::Waypoint> plan;  // from and back to the hole
  unsigned seed = 1;                              // error-model seed (emulators) of this mission
  double settle_time = 10.0;                      // [s] run on after the last waypoint
  double max_time = 20000.0;                      // [s] sim time limit
  bool multipath_fault = false;                   // fault usbl_multipath on for the whole mission
  // false: the USBL emulator's multipath near the margins and the glacier face is off (offset 0;
  // the same random draws, so a mission with and without it differs only by the multipath)
  bool usbl_multipath = true;
  std::size_t transponders = 0;  // deploy the world's first N transponders only (0 = all)
  // [s] rest at every waypoint but the last, as at a grid point's cast: thrusters idle, the
  // vehicle floats up against the ice and stays there, heading held, then dives to the next leg
  double rest_time = 0.0;
};

struct MissionResult {
  bool completed = false;          // every waypoint reached within max_time
  double duration = 0.0;           // [s] sim time
  double distance = 0.0;           // [m] true horizontal path length
  double return_error_aided = -1;  // [m] final horizontal error of the aided estimate
  double return_error_dr = -1;     // [m] final horizontal error of the DR-only estimate
  // Final horizontal error squared, normalised by the aided estimate's reported covariance (NEES,
  // 2 degrees of freedom: 2 on average for a consistent filter).
  double return_nees_aided = -1;
  double max_error_aided = 0.0;    // [m] over the mission
  double max_error_dr = 0.0;       // [m] over the mission, the DR-only twin
  double final_hole_distance = 0;  // [m] true final distance from the hole axis
  // [m] the least depth of base_link below the ice underside once the vehicle has left the
  // hole's first leg (a rest brings it up against the ice: about the hull's half height)
  double min_depth_below_ice = 1e9;
  unsigned fixes_accepted = 0;
  unsigned fixes_rejected = 0;
  double heading_error = 0.0;  // [rad] the aided filter's final heading-error estimate
  double scale_error = 0.0;    // [-] and DVL scale-error estimate
  unsigned imu_frames = 0, dvl_frames = 0, depth_frames = 0, usbl_frames = 0;  // parsed
  unsigned parse_errors = 0;  // checksum failures + resyncs over all parsers (0 expected)
  unsigned bottom_contacts = 0, wall_contacts = 0;
  // Every USBL fix the emulator made: slant range [m] and its horizontal error [m] per axis
  // against the truth at its time of validity (a check of the simulator, seed figure 2(b)).
  std::vector<std::array<double, 3>> usbl_errors;
  // Every 10 s of sim time: time [s], true x, y [m], aided error, DR error [m] (for plots).
  std::vector<std::array<double, 5>> trace;
};

class MissionHarness {
 public:
  /// Loads the repository's config/ (lake world, vehicle, sim, sim_sensors, the lake's water
  /// CSV, navigation.yaml over the filter's defaults `nav_filter_yaml`, as
  /// launch/navigation.launch loads them). Throws std::runtime_error naming the file on a bad
  /// configuration.
  MissionHarness(const std::string& config_dir, const std::string& nav_filter_yaml);

  /// Runs one mission; const and self-contained, so missions may run on several threads.
  MissionResult run(const MissionSpec& spec) const;

  /// True when a straight leg from `a` to `b` keeps at least `min_depth` [m] of water and
  /// `min_glacier_distance` [m] from the glacier face (sampled every 10 m).
  bool legInWater(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double min_depth,
                  double min_glacier_distance) const;

  const endurance_sim::LakeWorld& world() const { return *world_; }
  const endurance_sim::SimConfig& simConfig() const { return sim_config_; }

 private:
  std::shared_ptr<const endurance_sim::LakeWorld> world_;
  endurance_sim::VehicleModel sim_vehicle_;
  endurance_sim::SimConfig sim_config_;
  endurance_sim::emulators::EmulatorConfig sensors_;
  endurance_mission::VehicleModel control_vehicle_;
  endurance_nav::NavFilterConfig nav_config_;
  endurance_nav::Mounting mounting_;
  endurance_nav::RosFrames nav_frames_;
};

}  // namespace endurance_system_tests
