// Stand-alone node running the same ProfilerRos as the nodelet.
#include <ros/ros.h>

#include <memory>

#include "endurance_common/ros_params.h"
#include "endurance_sonde/profiler_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "profiler");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::unique_ptr<endurance_sonde::ProfilerRos> profiler;
  try {
    profiler = std::make_unique<endurance_sonde::ProfilerRos>(nh, pnh, ros::this_node::getName());
  } catch (const std::exception& e) {
    try {
      endurance_common::failStartup(ros::this_node::getName(), "sonde profiler", e);
    } catch (const std::exception&) {
      return 1;
    }
  }
  // Several threads: the manual-mode service waits while the control timer runs.
  ros::MultiThreadedSpinner spinner(3);
  spinner.spin();
  return 0;
}
