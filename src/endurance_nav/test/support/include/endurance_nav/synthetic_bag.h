// Writes a SyntheticMission as a mission bag with the drivers' topics and message types
// (imu/data, dvl/data, depth/fwd|aft/pressure, usbl/fix, sim/ground_truth, /tf_static), for
// replay regressions and benchmarks without the simulator.
#pragma once

#include "endurance_nav/ros_interface.h"
#include "endurance_nav/synthetic_mission.h"

#include <string>

namespace endurance_nav {

/// Sets the mission's sensor mounting to `mounting` (so the bag's /tf_static and the data agree).
void applyMounting(const Mounting& mounting, SyntheticConfig* config);

/// Bag times are mission times + `time_offset` [s]. Returns false with *error on failure.
bool writeSyntheticBag(const SyntheticConfig& config, const Mounting& mounting,
                       const std::string& path, double time_offset, std::size_t* messages,
                       std::string* error);

}  // namespace endurance_nav
