#include <ros/ros.h>

#include "lake_sim_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "lake_sim");
  endurance_sim::LakeSimRos sim(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!sim.init()) {
    return 1;
  }
  sim.run();
  return 0;
}
