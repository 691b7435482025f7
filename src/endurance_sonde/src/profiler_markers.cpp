// ProfilerRos: what it shows of the sonde. The fixed frames on the sonde (static tf), the sonde
// hanging under the spooler (tf) and the cable and sonde markers for rviz.
#include <geometry_msgs/TransformStamped.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>

#include "endurance_sonde/profiler_ros.h"

namespace endurance_sonde {

void ProfilerRos::publishFixedFrames() {
  // The altimeter face, looking down (x axis down, as sensor_msgs/Range expects its beam), and
  // the bottom camera beside it (optical axis z down, image x forward): fixed on the sonde, so
  // published once as static transforms.
  geometry_msgs::TransformStamped alt;
  alt.header.stamp = ros::Time::now();
  alt.header.frame_id = sonde_frame_;
  alt.child_frame_id = altimeter_frame_;
  alt.transform.translation.z = -profiler_->config().estimator.altimeter_offset;
  alt.transform.rotation.y = std::sqrt(0.5);  // +90 deg about y: x -> -z
  alt.transform.rotation.w = std::sqrt(0.5);
  geometry_msgs::TransformStamped cam;
  cam.header = alt.header;
  cam.child_frame_id = camera_frame_;
  cam.transform.translation.z = -profiler_->config().estimator.altimeter_offset;
  cam.transform.rotation.x = 1.0;  // 180 deg about x: z -> -z, y -> -y
  static_tf_.sendTransform({alt, cam});
}

void ProfilerRos::publishGeometry(const ros::Time& now) {
  const HeightEstimate e = profiler_->estimator().estimate(now.toSec());
  // Sonde below the cable exit: from the estimate when there is one, else from the payout.
  double drop = std::max(0.0, spooler_.payout);
  if (e.state != EstimatorState::UNINITIALIZED && have_odom_) {
    const double spooler_depth =
        -odom_.pose.pose.position.z + profiler_->config().spooler_depth_offset;
    drop = std::max(0.0, e.sonde_depth - spooler_depth);
  }
  geometry_msgs::TransformStamped tf;
  tf.header.stamp = now;
  tf.header.frame_id = spooler_frame_;
  tf.child_frame_id = sonde_frame_;
  tf.transform.translation.z = -drop;
  tf.transform.rotation.w = 1.0;
  // One transform per stamp: the control loop and the idle timer may both run at one sim-time
  // instant, and a repeated stamp makes every tf listener warn (TF_REPEATED_DATA).
  if (now > last_geometry_stamp_) {
    tf_.sendTransform(tf);
    last_geometry_stamp_ = now;
  }

  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker cable;
  cable.header = tf.header;
  cable.ns = "sonde_cable";
  cable.id = 0;
  cable.type = visualization_msgs::Marker::LINE_STRIP;
  cable.action = visualization_msgs::Marker::ADD;
  cable.pose.orientation.w = 1.0;
  cable.scale.x = 0.02;  // [m] drawn wider than the real 4 mm to be visible
  cable.color.r = 1.0;
  cable.color.g = 0.8;
  cable.color.b = 0.1;
  cable.color.a = 1.0;
  geometry_msgs::Point top;
  geometry_msgs::Point bottom;
  bottom.z = -drop;
  cable.points = {top, bottom};
  markers.markers.push_back(cable);
  visualization_msgs::Marker sonde;
  sonde.header = tf.header;
  sonde.header.frame_id = sonde_frame_;
  sonde.ns = "sonde_body";
  sonde.id = 1;
  sonde.type = visualization_msgs::Marker::CYLINDER;
  sonde.action = visualization_msgs::Marker::ADD;
  sonde.pose.orientation.w = 1.0;
  sonde.pose.position.z = -0.15;
  sonde.scale.x = 0.1;
  sonde.scale.y = 0.1;
  sonde.scale.z = 0.6;
  sonde.color.r = 0.2;
  sonde.color.g = 0.6;
  sonde.color.b = 1.0;
  sonde.color.a = 1.0;
  markers.markers.push_back(sonde);
  marker_pub_.publish(markers);
}

}  // namespace endurance_sonde
