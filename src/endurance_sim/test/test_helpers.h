#pragma once

#include <memory>
#include <string>

#include "endurance_sim/lake_world.h"
#include "endurance_sim/vehicle_model.h"

namespace endurance_sim {
namespace test {

inline std::string configDir() { return LAKE_CONFIG_DIR; }
inline std::string worldFile() { return configDir() + "/lake/west_lake_bonney.yaml"; }
inline std::string vehicleFile() { return configDir() + "/vehicle.yaml"; }
inline std::string simFile() { return configDir() + "/sim.yaml"; }

// The lake is loaded once per test binary: the grid parse is the slow part.
inline std::shared_ptr<const LakeWorld> lake() {
  static const std::shared_ptr<const LakeWorld> world =
      std::make_shared<const LakeWorld>(LakeWorld::load(worldFile()));
  return world;
}

}  // namespace test
}  // namespace endurance_sim
