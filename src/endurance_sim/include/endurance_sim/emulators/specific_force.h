// What an accelerometer triad reports between two samples: the mean specific force over the
// sample interval (the instrument integrates, as its delta-velocity output does), from the change
// of the world-frame velocity since the previous sample. The integral of what it reports then
// equals the true change of velocity, however the simulator's states fall between the samples
// and at any real-time factor. ROS-free; used by the device emulators and by the in-process
// mission harness.
#pragma once

#include <Eigen/Core>

#include "endurance_sim/emulators/device_models.h"

namespace endurance_sim {
namespace emulators {

class IntervalSpecificForce {
 public:
  /// `latest`: the newest simulator state (its `time` is ignored); `time` [s]: the sample instant;
  /// `gravity` [m/s^2]. Returns `latest` stamped `time` with specific_force in base_link. A
  /// sample at or before the previous one keeps latest.specific_force.
  Truth sample(const Truth& latest, double time, double gravity);

 private:
  bool have_previous_ = false;
  double previous_time_ = 0.0;                                   // [s]
  Eigen::Vector3d previous_velocity_ = Eigen::Vector3d::Zero();  // [m/s] map
};

}  // namespace emulators
}  // namespace endurance_sim
