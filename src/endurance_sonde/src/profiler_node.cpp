// Stand-alone node running the same ProfilerRos as the nodelet.
#include <ros/ros.h>

#include "endurance_sonde/profiler_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "profiler");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  endurance_sonde::ProfilerRos profiler(nh, pnh, ros::this_node::getName());
  if (!profiler.ok()) return 1;
  // Several threads: the manual-mode service waits while the control timer runs.
  ros::MultiThreadedSpinner spinner(3);
  spinner.spin();
  return 0;
}
