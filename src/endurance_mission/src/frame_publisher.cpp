// Publishes the static frames of the lake that are not part of the vehicle (melt_hole,
// usbl_transponder, ...) from the `~frames` parameter list, loaded from config/frames.yaml:
//   frames: [{parent: map, child: melt_hole, xyz: [0, 0, 0], rpy: [0, 0, 0]}, ...]
// tf2_ros's static_transform_publisher executable is not packaged on the target system.
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::vector<double> triple(XmlRpc::XmlRpcValue& v, const std::string& field) {
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() != 3)
    throw std::runtime_error(field + ": expected a list of 3 numbers");
  std::vector<double> out;
  for (int i = 0; i < 3; ++i) {
    if (v[i].getType() == XmlRpc::XmlRpcValue::TypeDouble)
      out.push_back(static_cast<double>(v[i]));
    else if (v[i].getType() == XmlRpc::XmlRpcValue::TypeInt)
      out.push_back(static_cast<int>(v[i]));
    else
      throw std::runtime_error(field + "[" + std::to_string(i) + "]: expected a number");
    if (!std::isfinite(out.back())) throw std::runtime_error(field + ": expected finite numbers");
  }
  return out;
}

std::string text(XmlRpc::XmlRpcValue& entry, const std::string& key, const std::string& field) {
  if (!entry.hasMember(key) || entry[key].getType() != XmlRpc::XmlRpcValue::TypeString)
    throw std::runtime_error(field + "." + key + ": expected a frame name (string)");
  const std::string s = entry[key];
  if (s.empty() || s[0] == '/')
    throw std::runtime_error(field + "." + key +
                             ": frame names are non-empty, without a leading '/'");
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "frame_publisher");
  ros::NodeHandle pnh("~");
  XmlRpc::XmlRpcValue frames;
  std::vector<geometry_msgs::TransformStamped> out;
  try {
    if (!pnh.getParam("frames", frames) || frames.getType() != XmlRpc::XmlRpcValue::TypeArray)
      throw std::runtime_error("~frames: expected a list of {parent, child, xyz, rpy}");
    for (int i = 0; i < frames.size(); ++i) {
      const std::string field = "~frames[" + std::to_string(i) + "]";
      XmlRpc::XmlRpcValue& e = frames[i];
      if (e.getType() != XmlRpc::XmlRpcValue::TypeStruct)
        throw std::runtime_error(field + ": expected {parent, child, xyz, rpy}");
      geometry_msgs::TransformStamped t;
      t.header.frame_id = text(e, "parent", field);
      t.child_frame_id = text(e, "child", field);
      if (!e.hasMember("xyz")) throw std::runtime_error(field + ".xyz: missing");
      const auto xyz = triple(e["xyz"], field + ".xyz");
      std::vector<double> rpy{0, 0, 0};
      if (e.hasMember("rpy")) rpy = triple(e["rpy"], field + ".rpy");
      t.transform.translation.x = xyz[0];
      t.transform.translation.y = xyz[1];
      t.transform.translation.z = xyz[2];
      tf2::Quaternion q;
      q.setRPY(rpy[0], rpy[1], rpy[2]);
      t.transform.rotation.x = q.x();
      t.transform.rotation.y = q.y();
      t.transform.rotation.z = q.z();
      t.transform.rotation.w = q.w();
      t.header.stamp = ros::Time::now();
      out.push_back(t);
    }
  } catch (const std::exception& e) {
    ROS_FATAL("frame_publisher: %s", e.what());
    return 2;
  }
  tf2_ros::StaticTransformBroadcaster broadcaster;
  broadcaster.sendTransform(out);
  ROS_INFO("frame_publisher: %zu static frame(s) published", out.size());
  ros::spin();
  return 0;
}
