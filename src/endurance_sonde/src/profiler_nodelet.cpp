// Nodelet wrapper: builds the ProfilerRos on the multi-threaded node handles (the manual-mode
// service waits for its move while the control timer keeps stepping it).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "endurance_common/ros_params.h"
#include "endurance_sonde/profiler_ros.h"

namespace endurance_sonde {
class ProfilerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      profiler_ =
          std::make_unique<ProfilerRos>(getMTNodeHandle(), getMTPrivateNodeHandle(), getName());
    } catch (const std::exception& e) {
      // The loader process exits non-zero: roslaunch's respawn / required act on it.
      endurance_common::failStartup(getName(), "sonde profiler", e);
    }
  }

  std::unique_ptr<ProfilerRos> profiler_;
};
}  // namespace endurance_sonde

PLUGINLIB_EXPORT_CLASS(endurance_sonde::ProfilerNodelet, nodelet::Nodelet)
