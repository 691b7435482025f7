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
#include <tf2/utils.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "endurance_common/ros_params.h"
#include "endurance_mission/waypoint_follower.h"

namespace {

using endurance_common::ParamError;
using endurance_common::ParamReader;
using endurance_common::ParamValue;
using endurance_common::Range;

// The ranges of endurance_mission::validate(): depth [m] positive down, surge speed [m/s].
const Range kDepth = Range::closed(0.5, 60.0);
const Range kSpeed = Range::aboveTo(0.0, 1.0);

std::vector<endurance_mission::Waypoint> loadPlan(ParamReader& params) {
  const std::string plan =
      params.choice("plan", "out_and_back", {"out_and_back", "lawnmower", "waypoints"});
  if (plan == "waypoints") {
    const ParamValue* list = params.raw("waypoints");
    if (list == nullptr || list->type() != ParamValue::Type::kList) {
      throw ParamError("~waypoints", "~waypoints: expected a list of {x, y, depth, speed}");
    }
    std::vector<endurance_mission::Waypoint> out;
    for (std::size_t i = 0; i < list->items().size(); ++i) {
      const std::string f = "~waypoints[" + std::to_string(i) + "]";
      if (list->items()[i].type() != ParamValue::Type::kMap) {
        throw ParamError(f, f + ": expected {x, y, depth, speed}");
      }
      ParamReader w(list->items()[i], f + "/");
      endurance_mission::Waypoint p;
      p.x = w.requiredNumber("x", Range::any(), "m");
      p.y = w.requiredNumber("y", Range::any(), "m");
      p.depth = w.requiredNumber("depth", kDepth, "m");
      p.speed = w.requiredNumber("speed", kSpeed, "m/s");
      endurance_common::warnUnread(w, "scripted_path");
      out.push_back(p);
    }
    return out;
  }
  const double depth = params.number("depth", 5.0, kDepth, "m");
  const double speed = params.number("speed", 0.4, kSpeed, "m/s");
  const double bearing =
      params.number("bearing", 0.0, Range::closed(-2.0 * M_PI, 2.0 * M_PI), "rad");
  if (plan == "out_and_back") {
    const double range = params.number("range", 100.0, Range::aboveTo(0.0, 3000.0), "m");
    return endurance_mission::outAndBack(range, bearing, depth, speed);
  }
  const double len = params.number("lane_length", 200.0, Range::aboveTo(0.0, 3000.0), "m");
  const double spacing = params.number("spacing", 20.0, Range::aboveTo(0.0, 500.0), "m");
  const int lanes = static_cast<int>(params.integer("lanes", 4, 1, 100));
  return endurance_mission::lawnmower(len, spacing, lanes, bearing, depth, speed);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "scripted_path");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<endurance_mission::WaypointFollower> follower;
  double start_delay = 0.0;  // [s] of odometry stamps before the first setpoint
  try {
    ParamReader params = endurance_common::privateParams(pnh);
    follower = std::make_unique<endurance_mission::WaypointFollower>(
        loadPlan(params), endurance_mission::FollowerConfig{});
    start_delay = params.number("start_delay", 0.0, Range::closed(0.0, 3600.0), "s");
    endurance_common::warnUnread(params, "scripted_path");
  } catch (const std::exception& e) {
    try {
      endurance_common::failStartup(ros::this_node::getName(), "scripted path", e);
    } catch (const std::exception&) {
      return 2;  // logged and on /diagnostics
    }
  }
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
    const double yaw = tf2::getYaw(m->pose.pose.orientation);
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
