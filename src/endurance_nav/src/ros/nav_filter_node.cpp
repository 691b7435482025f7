// The navigation filter in a process of its own: NavFilterNodelet hosted as `nodelet standalone`
// would host it, with two differences that matter when it crashes or is misconfigured:
//  - one process, no bond: when it dies (SIGKILL, segfault) roslaunch's respawn starts it again
//    at once, and it resumes from its checkpoint; a manager + loader pair instead waits for the
//    loader to notice the broken bond (about 6 s) before the filter is loaded again;
//  - a filter that cannot start (an invalid parameter: onInit throws) ends the process with
//    status 1, where `nodelet standalone` would spin on with nothing loaded.
// Nothing else of the vehicle shares this process, so a crash in the filter takes none of the
// drivers, the controller or the profiler with it.
#include <nodelet/loader.h>
#include <ros/ros.h>

#include <string>
#include <vector>

int main(int argc, char** argv) {
  ros::init(argc, argv, "nav_filter");
  nodelet::Loader loader(false);  // no load/unload services: this process hosts one nodelet
  const ros::M_string remappings;  // ros::init has applied the command line's remappings
  const std::vector<std::string> nodelet_argv;
  if (!loader.load(ros::this_node::getName(), "endurance_nav/NavFilterNodelet", remappings,
                   nodelet_argv)) {
    return 1;  // the reason is logged (FATAL) by the nodelet
  }
  ros::spin();
  return 0;
}
