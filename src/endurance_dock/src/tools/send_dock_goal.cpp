// send_dock_goal: sends one endurance_msgs/Dock goal and prints the result (operator tool, and
// the scripted goal of the melt-hole approach view's screenshot test).
//
//   rosrun endurance_dock send_dock_goal [--mode ascend|descend] [--search-radius M]
//                                        [--max-spirals N] [--target-depth M] [--server-wait S]
//
// Exit status: 0 succeeded, 1 any other outcome, 2 bad arguments or no action server.

#include <actionlib/client/simple_action_client.h>
#include <endurance_msgs/DockAction.h>
#include <ros/ros.h>

#include <boost/program_options.hpp>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>
#include "endurance_common/command_line.h"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  ros::init(argc, argv, "send_dock_goal", ros::init_options::AnonymousName);
  endurance_msgs::DockGoal goal;
  goal.mode = endurance_msgs::DockGoal::MODE_ASCEND;
  std::string mode = "ascend";
  double search_radius = goal.search_radius_max;  // [m]
  long max_spirals = 0;                     // a signed reader: "-1" must not wrap to a huge count
  double target_depth = goal.target_depth;  // [m]
  double server_wait = 30.0;                // [s]
  po::options_description options("usage: send_dock_goal [options]");
  options.add_options()                                                                  //
      ("mode", po::value(&mode)->value_name("ascend|descend"), "docking mode (ascend)")  //
      ("search-radius", po::value(&search_radius)->value_name("M"),
       "largest spiral radius [m] (0: the server's)")                                         //
      ("max-spirals", po::value(&max_spirals)->value_name("N"), "spirals (0: the server's)")  //
      ("target-depth", po::value(&target_depth)->value_name("M"), "DESCEND stop depth [m]")   //
      ("server-wait", po::value(&server_wait)->value_name("S"),
       "wait for the action server [s], (0, 3600]");
  // ros::init has taken the remappings out of argv; every remaining word is an option or value.
  po::variables_map vm;
  const std::string error = endurance_common::parseCommandLine(argc, argv, options, &vm);
  if (!error.empty()) {
    std::fprintf(stderr, "send_dock_goal: %s\n", error.c_str());
    std::cerr << options;
    return 2;
  }
  if (mode != "ascend" && mode != "descend") {
    std::fprintf(stderr, "send_dock_goal: --mode must be ascend or descend, got '%s'\n",
                 mode.c_str());
    std::cerr << options;
    return 2;
  }
  goal.mode = mode == "ascend" ? endurance_msgs::DockGoal::MODE_ASCEND
                               : endurance_msgs::DockGoal::MODE_DESCEND;
  goal.search_radius_max = search_radius;
  if (max_spirals < 0 || max_spirals > static_cast<long>(UINT32_MAX)) {
    std::fprintf(stderr, "send_dock_goal: --max-spirals must be a count >= 0, got %ld\n",
                 max_spirals);
    return 2;
  }
  goal.max_spirals = static_cast<uint32_t>(max_spirals);
  goal.target_depth = target_depth;
  if (!(server_wait > 0.0 && server_wait <= 3600.0)) {
    std::fprintf(stderr, "send_dock_goal: --server-wait must be in (0, 3600] s\n");
    return 2;
  }
  actionlib::SimpleActionClient<endurance_msgs::DockAction> client("dock", true);
  if (!client.waitForServer(ros::Duration(server_wait))) {
    std::fprintf(stderr, "send_dock_goal: no action server 'dock' within %.0f s\n", server_wait);
    return 2;
  }
  client.sendGoal(goal);
  if (!client.waitForResult() || !client.getState().isDone()) {
    std::fprintf(stderr, "send_dock_goal: stopped before a result (%s)\n",
                 client.getState().toString().c_str());
    return 1;
  }
  const endurance_msgs::DockResultConstPtr r = client.getResult();
  if (!r) {
    std::fprintf(stderr, "send_dock_goal: no result\n");
    return 1;
  }
  std::printf("outcome %u: %s (%u spiral(s), %.1f s, lateral sigma %.3f m)\n", r->outcome,
              r->message.c_str(), r->spirals_flown, r->duration, r->lateral_sigma);
  return r->outcome == endurance_msgs::DockResult::OUTCOME_SUCCEEDED ? 0 : 1;
}
