// Test helper: drives NavFilter instances from a SyntheticMission.
#pragma once

#include "endurance_nav/nav_filter.h"
#include "endurance_nav/synthetic_mission.h"

#include <functional>

namespace endurance_nav {
namespace test {

/// Feeds every event to `filter` (USBL only when use_usbl); `hook` runs after each IMU event.
inline void runMission(SyntheticMission* mission, NavFilter* filter, bool use_usbl,
                       const std::function<void(const SyntheticEvent&)>& hook = nullptr) {
  SyntheticEvent e;
  while (mission->next(&e)) {
    switch (e.type) {
      case SyntheticEvent::Type::kImu:
        filter->addImu(e.imu);
        if (hook) hook(e);
        break;
      case SyntheticEvent::Type::kDvl:
        filter->addDvl(e.dvl);
        break;
      case SyntheticEvent::Type::kPressure:
        filter->addPressure(e.pressure);
        break;
      case SyntheticEvent::Type::kUsbl:
        if (use_usbl) filter->addUsbl(e.usbl);
        break;
    }
  }
}

inline NavFilterConfig filterConfigFor(const SyntheticConfig& sc) {
  NavFilterConfig fc;
  fc.usbl = sc.usbl;
  fc.dvl = sc.dvl;
  fc.depth = sc.depth_sensors;
  fc.water = sc.water;
  fc.initial_position =
      Eigen::Vector3d(sc.waypoints.front().x(), sc.waypoints.front().y(), -sc.depth);
  return fc;
}

}  // namespace test
}  // namespace endurance_nav
