// The ROS side of the parameter reader: a node's parameters as a ParamValue tree, the warning
// about keys nobody read, and the visible failure of a node or nodelet whose parameters are
// invalid (an ERROR diagnostic, the error logged, and an exception that makes the nodelet loader
// exit non-zero so that roslaunch's respawn / required act).
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <exception>
#include <string>

#include "endurance_common/params.h"

namespace endurance_common {

/// Converts a parameter-server value (the server's types: bool, int, double, string, array,
/// struct; others become kNone).
inline ParamValue fromXmlRpc(XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return ParamValue::boolean(static_cast<bool>(v));
    case XmlRpc::XmlRpcValue::TypeInt:
      return ParamValue::integer(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return ParamValue::real(static_cast<double>(v));
    case XmlRpc::XmlRpcValue::TypeString:
      return ParamValue::text(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      std::vector<ParamValue> items;
      for (int i = 0; i < v.size(); ++i) items.push_back(fromXmlRpc(v[i]));
      return ParamValue::list(std::move(items));
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      std::map<std::string, ParamValue> members;
      for (auto it = v.begin(); it != v.end(); ++it) members[it->first] = fromXmlRpc(it->second);
      return ParamValue::map(std::move(members));
    }
    default:
      return ParamValue();
  }
}

/// Every parameter below the node handle's namespace, as one tree (an empty map when none).
inline ParamValue paramTree(const ros::NodeHandle& nh) {
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(nh.getNamespace(), v) || v.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    return ParamValue::map({});
  }
  return fromXmlRpc(v);
}

/// A reader of a node's private parameters (errors name them as "~name").
inline ParamReader privateParams(const ros::NodeHandle& pnh) {
  return ParamReader(paramTree(pnh), "~");
}

/// Warns, once, about every private key that no reader asked for; returns how many.
inline std::size_t warnUnread(const ParamReader& params, const std::string& node_name) {
  const std::string msg = params.unreadMessage();
  if (!msg.empty()) ROS_WARN("%s: %s", node_name.c_str(), msg.c_str());
  return params.unread().size();
}

/// A node or nodelet could not start (e.g. a parameter outside its range): publishes an ERROR
/// status on /diagnostics (latched; waits up to 1 s for a monitor to connect), logs it as FATAL
/// and throws it on, so that a nodelet's loader process exits non-zero and a node's main can
/// return non-zero. Only on the way out of a failed start, never in a running loop.
[[noreturn]] inline void failStartup(const std::string& node_name, const std::string& hardware_id,
                                     const std::exception& error) {
  ROS_FATAL("%s: cannot start: %s", node_name.c_str(), error.what());
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 1, true);
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  diagnostic_msgs::DiagnosticStatus status;
  status.level = diagnostic_msgs::DiagnosticStatus::ERROR;
  status.name = node_name + ": startup";
  status.hardware_id = hardware_id;
  status.message = std::string("cannot start: ") + error.what();
  array.status.push_back(status);
  pub.publish(array);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(1.0);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < deadline && ros::ok()) {
    ros::WallDuration(0.02).sleep();
  }
  ros::WallDuration(0.1).sleep();  // let the latched message reach a monitor that just connected
  const auto* param_error = dynamic_cast<const ParamError*>(&error);
  throw ParamError(param_error ? param_error->field() : "", node_name + ": " + error.what());
}

}  // namespace endurance_common
