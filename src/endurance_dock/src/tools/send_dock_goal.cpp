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

#include <cstdio>
#include <exception>
#include <string>

namespace {

void usage() {
  std::fprintf(stderr,
               "usage: send_dock_goal [--mode ascend|descend] [--search-radius M] "
               "[--max-spirals N] [--target-depth M] [--server-wait S]\n");
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "send_dock_goal", ros::init_options::AnonymousName);
  endurance_msgs::DockGoal goal;
  goal.mode = endurance_msgs::DockGoal::MODE_ASCEND;
  double server_wait = 30.0;  // [s]
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "send_dock_goal: missing value after %s\n", a.c_str());
      usage();
      return 2;
    }
    const std::string v = argv[++i];
    try {
      if (a == "--mode" && (v == "ascend" || v == "descend")) {
        goal.mode = v == "ascend" ? endurance_msgs::DockGoal::MODE_ASCEND
                                  : endurance_msgs::DockGoal::MODE_DESCEND;
      } else if (a == "--search-radius") {
        goal.search_radius_max = std::stod(v);
      } else if (a == "--max-spirals") {
        goal.max_spirals = static_cast<uint32_t>(std::stoul(v));
      } else if (a == "--target-depth") {
        goal.target_depth = std::stod(v);
      } else if (a == "--server-wait") {
        server_wait = std::stod(v);
      } else {
        std::fprintf(stderr, "send_dock_goal: unknown option or value: %s %s\n", a.c_str(),
                     v.c_str());
        usage();
        return 2;
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "send_dock_goal: bad value '%s' for %s\n", v.c_str(), a.c_str());
      return 2;
    }
  }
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
