#include "endurance_sim/emulators/specific_force.h"

#include <Eigen/Geometry>

namespace endurance_sim {
namespace emulators {

Truth IntervalSpecificForce::sample(const Truth& latest, double time, double gravity) {
  Truth t = latest;
  t.time = time;
  const Eigen::Vector3d v_world = latest.state.orientation * latest.state.linear_velocity;
  if (have_previous_ && time > previous_time_) {
    const Eigen::Vector3d a_world = (v_world - previous_velocity_) / (time - previous_time_);
    t.specific_force =
        latest.state.orientation.inverse() * (a_world + Eigen::Vector3d(0.0, 0.0, gravity));
  }
  if (!have_previous_ || time > previous_time_) {
    previous_time_ = time;
    previous_velocity_ = v_world;
    have_previous_ = true;
  }
  return t;
}

}  // namespace emulators
}  // namespace endurance_sim
