// Publishes the static frames of the lake that are not part of the vehicle (melt_hole,
// usbl_transponder, ...) from the `~frames` parameter list, loaded from config/frames.yaml:
//   frames: [{parent: map, child: melt_hole, xyz: [0, 0, 0], rpy: [0, 0, 0]}, ...]
// tf2_ros's static_transform_publisher executable is not packaged on the target system.
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>
#include <string>
#include <vector>

#include "endurance_common/ros_params.h"

namespace {

using endurance_common::ParamError;
using endurance_common::ParamReader;
using endurance_common::ParamValue;
using endurance_common::Range;

// One entry {parent, child, xyz [m], rpy [rad]} of ~frames; warns about its unknown keys.
geometry_msgs::TransformStamped readFrame(const ParamValue& entry, const std::string& field) {
  if (entry.type() != ParamValue::Type::kMap) {
    throw ParamError(field, field + ": expected {parent, child, xyz, rpy}");
  }
  ParamReader e(entry, field + "/");
  geometry_msgs::TransformStamped t;
  t.header.frame_id = e.frame("parent", "");
  t.child_frame_id = e.frame("child", "");
  if (!e.has("xyz")) {
    throw ParamError(e.field("xyz"), e.field("xyz") + " is required (3 numbers [m])");
  }
  const std::vector<double> xyz = e.numbers("xyz", {}, 3, Range::closed(-1.0e5, 1.0e5), "m");
  const std::vector<double> rpy =
      e.numbers("rpy", {0.0, 0.0, 0.0}, 3, Range::closed(-2.0 * M_PI, 2.0 * M_PI), "rad");
  endurance_common::warnUnread(e, "frame_publisher");
  t.transform.translation.x = xyz[0];
  t.transform.translation.y = xyz[1];
  t.transform.translation.z = xyz[2];
  tf2::Quaternion q;
  q.setRPY(rpy[0], rpy[1], rpy[2]);
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "frame_publisher");
  ros::NodeHandle pnh("~");
  std::vector<geometry_msgs::TransformStamped> out;
  try {
    ParamReader params = endurance_common::privateParams(pnh);
    const ParamValue* frames = params.raw("frames");
    if (frames == nullptr || frames->type() != ParamValue::Type::kList) {
      throw ParamError("~frames", "~frames: expected a list of {parent, child, xyz, rpy}");
    }
    for (std::size_t i = 0; i < frames->items().size(); ++i) {
      geometry_msgs::TransformStamped t =
          readFrame(frames->items()[i], "~frames[" + std::to_string(i) + "]");
      t.header.stamp = ros::Time::now();
      out.push_back(t);
    }
    endurance_common::warnUnread(params, "frame_publisher");
  } catch (const std::exception& e) {
    try {
      endurance_common::failStartup(ros::this_node::getName(), "lake frames", e);
    } catch (const std::exception&) {
      return 2;  // logged and on /diagnostics
    }
  }
  tf2_ros::StaticTransformBroadcaster broadcaster;
  broadcaster.sendTransform(out);
  ROS_INFO("frame_publisher: %zu static frame(s) published", out.size());
  ros::spin();
  return 0;
}
