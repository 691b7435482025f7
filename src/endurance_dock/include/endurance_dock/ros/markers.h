// rviz marker boilerplate shared by the docking nodes (ROS header: not part of the core).
#pragma once

#include <std_msgs/Header.h>
#include <visualization_msgs/Marker.h>

#include <string>

namespace endurance_dock {

/// A marker with identity pose, `scale` [m] on every axis (line width for lines, letter height
/// for text) and colour r, g, b, a in [0, 1].
inline visualization_msgs::Marker makeMarker(const std_msgs::Header& header, const std::string& ns,
                                             int type, double scale, float r, float g, float b,
                                             float a) {
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = ns;
  m.type = type;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = scale;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = a;
  return m;
}

}  // namespace endurance_dock
