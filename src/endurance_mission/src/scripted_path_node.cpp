// Flies a scripted path (out-and-back or lawnmower from the hole, or waypoints from a parameter
// list) through the velocity controller, until the mission executive exists. Publishes
// cmd/velocity from `odom`; publishes `scripted_path/done` (std_msgs/Bool, latched) at the end.
//   ~plan: out_and_back | lawnmower | waypoints
//   ~range, ~bearing (out_and_back); ~lane_length, ~spacing, ~lanes, ~bearing (lawnmower);
//   ~waypoints: [{x, y, depth, speed}, ...]; ~depth [m], ~speed [m/s]; ~start_delay [s]
#include <endurance_msgs/VelocitySetpoint.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <memory>

#include "endurance_mission/waypoint_follower.h"

namespace {

double member(XmlRpc::XmlRpcValue& v, const char* key, const std::string& field) {
  if (!v.hasMember(key)) throw std::invalid_argument(field + "." + key + ": missing");
  XmlRpc::XmlRpcValue& x = v[key];
  if (x.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(x);
  if (x.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(x);
  throw std::invalid_argument(field + "." + key + ": expected a number");
}

std::vector<endurance_mission::Waypoint> loadPlan(ros::NodeHandle& pnh) {
  const std::string plan = pnh.param<std::string>("plan", "out_and_back");
  const double depth = pnh.param("depth", 5.0), speed = pnh.param("speed", 0.4);
  const double bearing = pnh.param("bearing", 0.0);
  if (plan == "out_and_back") {
    const double range = pnh.param("range", 100.0);
    if (!(range > 0.0 && range <= 3000.0))
      throw std::invalid_argument("~range: " + std::to_string(range) + " outside (0, 3000] m");
    return endurance_mission::outAndBack(range, bearing, depth, speed);
  }
  if (plan == "lawnmower") {
    const double len = pnh.param("lane_length", 200.0), spacing = pnh.param("spacing", 20.0);
    const int lanes = pnh.param("lanes", 4);
    if (!(len > 0.0 && len <= 3000.0))
      throw std::invalid_argument("~lane_length: outside (0, 3000] m");
    if (!(spacing > 0.0 && spacing <= 500.0))
      throw std::invalid_argument("~spacing: outside (0, 500] m");
    if (lanes < 1 || lanes > 100) throw std::invalid_argument("~lanes: outside 1..100");
    return endurance_mission::lawnmower(len, spacing, lanes, bearing, depth, speed);
  }
  if (plan == "waypoints") {
    XmlRpc::XmlRpcValue list;
    if (!pnh.getParam("waypoints", list) || list.getType() != XmlRpc::XmlRpcValue::TypeArray)
      throw std::invalid_argument("~waypoints: expected a list of {x, y, depth, speed}");
    std::vector<endurance_mission::Waypoint> out;
    for (int i = 0; i < list.size(); ++i) {
      const std::string f = "~waypoints[" + std::to_string(i) + "]";
      if (list[i].getType() != XmlRpc::XmlRpcValue::TypeStruct)
        throw std::invalid_argument(f + ": expected {x, y, depth, speed}");
      out.push_back({member(list[i], "x", f), member(list[i], "y", f), member(list[i], "depth", f),
                     member(list[i], "speed", f)});
    }
    return out;
  }
  throw std::invalid_argument("~plan: '" + plan +
                              "' is not one of out_and_back, lawnmower, waypoints");
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "scripted_path");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<endurance_mission::WaypointFollower> follower;
  try {
    follower = std::make_unique<endurance_mission::WaypointFollower>(
        loadPlan(pnh), endurance_mission::FollowerConfig{});
  } catch (const std::exception& e) {
    ROS_FATAL("scripted_path: %s", e.what());
    return 2;
  }
  const double start_delay = pnh.param("start_delay", 0.0);
  ros::Publisher pub = nh.advertise<endurance_msgs::VelocitySetpoint>("cmd/velocity", 10);
  ros::Publisher done_pub = nh.advertise<std_msgs::Bool>("scripted_path/done", 1, true);
  std_msgs::Bool done;
  done.data = false;
  done_pub.publish(done);
  ros::Time start;
  std::size_t last_index = 0;
  auto odom_cb = [&](const nav_msgs::Odometry::ConstPtr& m) {
    if (start.isZero()) start = m->header.stamp;
    if ((m->header.stamp - start).toSec() < start_delay) return;
    const auto& q = m->pose.pose.orientation;
    const double yaw =
        std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    const auto sp = follower->update({m->pose.pose.position.x, m->pose.pose.position.y}, yaw);
    if (follower->index() != last_index) {
      last_index = follower->index();
      ROS_INFO("scripted_path: waypoint %zu/%zu reached", last_index, follower->size());
    }
    endurance_msgs::VelocitySetpoint out;
    out.header.stamp = m->header.stamp;
    out.surge = sp.surge;
    out.depth_mode = endurance_msgs::VelocitySetpoint::DEPTH_MODE_HOLD;
    out.depth = sp.depth;
    out.heading_mode = endurance_msgs::VelocitySetpoint::HEADING_MODE_HOLD;
    out.heading = sp.heading;
    pub.publish(out);
    if (follower->done() && !done.data) {
      done.data = true;
      done_pub.publish(done);
    }
  };
  ros::Subscriber sub = nh.subscribe<nav_msgs::Odometry>("odom", 10, odom_cb);
  ros::spin();
  return 0;
}
