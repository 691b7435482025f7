// ROS side of endurance_nav (not part of the core): message <-> core conversions, sensor mounting
// from tf or parameters, parameter loading. Shared by the nodelet and the nav_replay tool.
#pragma once

#include "endurance_nav/nav_filter.h"

#include <endurance_common/params.h>

#include <endurance_msgs/Dvl.h>
#include <endurance_msgs/NavStatus.h>
#include <endurance_msgs/UsblFix.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <tf2/buffer_core.h>

#include <Eigen/Geometry>

#include <string>
#include <utility>
#include <vector>

namespace endurance_nav {

struct RosFrames {
  std::string map = "map";
  std::string odom = "odom";
  std::string base = "base_link";
  std::string imu = "imu_link";
  std::string dvl = "dvl_link";
  std::string usbl = "usbl_link";
  std::string depth_fwd = "depth_fwd_link";
  std::string depth_aft = "depth_aft_link";
  std::string transponder = "usbl_transponder";
  // (id, frame) of each transponder in map, from the `~transponders` parameter ({id: frame});
  // empty: the one transponder at `transponder`, whatever id its fixes carry.
  std::vector<std::pair<std::string, std::string>> transponders;
};

/// Sensor frames in base_link, the transponder in map.
struct Mounting {
  Eigen::Isometry3d imu = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d dvl = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d usbl = Eigen::Isometry3d::Identity();
  Eigen::Vector3d depth_fwd = Eigen::Vector3d::Zero();
  Eigen::Vector3d depth_aft = Eigen::Vector3d::Zero();
  Eigen::Vector3d transponder = Eigen::Vector3d::Zero();
  bool transponder_ids = false;           // RosFrames::transponders was set
  std::vector<Transponder> transponders;  // those of RosFrames::transponders found in tf
};

/// The values of src/endurance_mission/urdf/endurance.urdf and config/frames.yaml.
Mounting defaultMounting();

/// Fills whatever of `mounting` tf knows; returns the frames it could not find (empty = all).
std::string lookupMounting(const tf2::BufferCore& buffer, const RosFrames& frames,
                           Mounting* mounting);

void applyMounting(const Mounting& mounting, NavFilterConfig* config);

/// Reads the filter's parameters (defaults in code) from a node's private namespace
/// (endurance_common::privateParams) or from the YAML files the launch files load (params.h);
/// throws endurance_common::ParamError naming the parameter and its allowed range. The keys it
/// reads are marked in `params`, so the caller can warn about the others.
NavFilterConfig loadConfig(endurance_common::ParamReader& params, Mounting* mounting,
                           RosFrames* frames);
/// The same from a parameter tree, for callers that do not report unread keys.
NavFilterConfig loadConfig(const endurance_common::ParamValue& params, Mounting* mounting,
                           RosFrames* frames);

/// The nodelet's own parameters (config/nav_filter.yaml), beside the filter's.
struct NodeletParams {
  bool publish_tf = true;
  bool use_tf_mounting = true;
  double tf_wait = 5.0;  // [s] wall time
  std::string checkpoint_file;
  double checkpoint_period = 1.0;   // [s]
  double resume_max_age = 600.0;    // [s]
  double orientation_sigma = 0.01;  // [rad]
  double rate_sigma = 0.005;        // [rad/s]
  double status_rate = 1.0;         // [Hz]
  int odom_decimation = 1;
};
NodeletParams loadNodeletParams(endurance_common::ParamReader& params);

ImuSample toCore(const sensor_msgs::Imu& msg, const Eigen::Isometry3d& imu_in_base);
DvlSample toCore(const endurance_msgs::Dvl& msg);
PressureSample toCore(const sensor_msgs::FluidPressure& msg, int sensor);
/// False when the fix is flagged invalid by the USBL system.
bool toCore(const endurance_msgs::UsblFix& msg, UsblFix* fix);

nav_msgs::Odometry toOdometry(const NavState& state, const RosFrames& frames,
                              double orientation_variance, double rate_variance);
geometry_msgs::TransformStamped mapToOdom(const NavState& state, const RosFrames& frames);
geometry_msgs::TransformStamped odomToBase(const NavState& state, const RosFrames& frames);
endurance_msgs::NavStatus toStatus(const NavState& state, const RosFrames& frames, bool started,
                                   bool resumed);
geometry_msgs::PoseWithCovarianceStamped toFixPose(const FixReport& report, const RosFrames& frames,
                                                   double vehicle_z);

/// sqrt of the larger eigenvalue of the horizontal position covariance [m].
double largerSigma(const Eigen::Matrix3d& position_covariance);

}  // namespace endurance_nav
