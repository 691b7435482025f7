#include "endurance_mission/rviz/trigger_call.h"

#include <ros/ros.h>
#include <std_srvs/Trigger.h>

namespace endurance_mission {
namespace panel {

Outcome callTrigger(const std::string& ns, const std::string& service, double wait_s) {
  ros::NodeHandle nh(ns);
  ros::ServiceClient client = nh.serviceClient<std_srvs::Trigger>(service);
  const std::string name = client.getService();
  if (!client.waitForExistence(ros::Duration(wait_s))) {
    return {false, false, name + " not available"};
  }
  std_srvs::Trigger srv;
  if (!client.call(srv)) return {false, false, name + ": call failed"};
  return {true, static_cast<bool>(srv.response.success), srv.response.message};
}

}  // namespace panel
}  // namespace endurance_mission
