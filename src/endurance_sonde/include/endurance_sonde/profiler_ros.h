// ROS wrapper of the profiler: the endurance_msgs/Profile action server, the manual-mode service,
// the winch command, the binned profile, sonde_link in tf and the cable marker. All decisions are
// made by the ROS-free core (the Profiler); whether the vehicle rests against the ice is the
// mission's decision (mission/ice_pick), taken as it comes. This class only converts messages and
// keeps time. Parameters are read in profiler_params.cpp, tf and markers
// are published from profiler_markers.cpp.
#pragma once

#include <actionlib/server/simple_action_server.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <endurance_msgs/Dvl.h>
#include <endurance_msgs/IcePickState.h>
#include <endurance_msgs/ProfileAction.h>
#include <endurance_msgs/SondeSample.h>
#include <endurance_msgs/SpoolManual.h>
#include <endurance_msgs/SpoolerState.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "endurance_common/params.h"
#include "endurance_sonde/profiler.h"

namespace endurance_sonde {
class ProfilerRos {
 public:
  // nh: topics (relative names); pnh: private parameters; name: for logs and the action server.
  ProfilerRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);
  ~ProfilerRos();
  ProfilerRos(const ProfilerRos&) = delete;
  ProfilerRos& operator=(const ProfilerRos&) = delete;

  // Throws (endurance_common::ParamError, std::invalid_argument) naming the parameter and its
  // allowed range when a parameter is invalid; nothing is started then.

 private:
  // profiler_params.cpp
  void loadParameters(endurance_common::ParamReader& params, ProfilerConfig* config);
  // profiler_markers.cpp
  void publishFixedFrames();
  void executeCb(const endurance_msgs::ProfileGoalConstPtr& goal);
  void executeCast(const endurance_msgs::ProfileGoalConstPtr& goal);
  bool manualCb(endurance_msgs::SpoolManual::Request& req,
                endurance_msgs::SpoolManual::Response& res);
  void spoolerCb(const endurance_msgs::SpoolerState::ConstPtr& msg);
  void altimeterCb(const sensor_msgs::Range::ConstPtr& msg);
  void sampleCb(const endurance_msgs::SondeSample::ConstPtr& msg);
  void odomCb(const nav_msgs::Odometry::ConstPtr& msg);
  void icePickCb(const endurance_msgs::IcePickState::ConstPtr& msg);
  void dvlCb(const endurance_msgs::Dvl::ConstPtr& msg);
  void timerCb(const ros::TimerEvent& event);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  // All below: call with mutex_ held.
  SpoolCommandOut stepLocked(const ros::Time& now);
  // Sends the winch command when the drive has a new state to act on, the mode changed, the
  // keep-alive is due or `force`; the LED and picture triggers every time.
  void publishCommand(const SpoolCommandOut& cmd, const ros::Time& now, bool force = false);
  void publishSpoolerCommand(const SpoolCommandOut& cmd, const ros::Time& now);
  void publishSafeStop(const ros::Time& now);
  void publishGeometry(const ros::Time& now);  // profiler_markers.cpp
  void setPriorLocked(const ros::Time& now);
  endurance_msgs::ProfileResult makeResult() const;
  void publishProfile(const ros::Time& now);

  std::string name_;
  bool ok_ = false;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> goal_running_{false};
  std::mutex mutex_;
  std::unique_ptr<Profiler> profiler_;

  // Parameters.
  std::string spooler_frame_ = "spooler_link";
  std::string sonde_frame_ = "sonde_link";
  std::string altimeter_frame_ = "sonde_altimeter_link";
  std::string camera_frame_ = "sonde_camera_optical_frame";
  std::string map_frame_ = "map";
  double control_rate_ = 20.0;        // [Hz]
  double spooler_timeout_ = 0.5;      // [s]
  double odom_timeout_ = 1.0;         // [s] odometry or ice-pick state older: not ice-picked
  double dvl_depth_offset_ = 0.0;     // [m] DVL transducer below the vehicle depth reference
  double dvl_timeout_ = 5.0;          // [s] older altitudes are not used as a prior
  double prior_sigma_ = 0.5;          // [m]
  double known_bottom_depth_ = -1.0;  // [m] < 0: none
  double known_bottom_sigma_ = 0.3;   // [m]
  double manual_timeout_ = 600.0;     // [s]

  // Latest inputs.
  SpoolerInput spooler_;
  ros::Time spooler_received_;
  bool have_odom_ = false;
  ros::Time odom_received_;
  nav_msgs::Odometry odom_;
  VehicleInput vehicle_;   // the latest nav/odom, as given to the profiler
  IcePickInput ice_pick_;  // the latest mission/ice_pick, as given to the profiler
  bool have_dvl_ = false;
  ros::Time dvl_received_;
  double dvl_altitude_ = 0.0;
  unsigned cast_number_ = 0;
  ros::Time cast_start_;
  geometry_msgs::Point cast_position_;
  double last_sonde_depth_ = 0.0;

  static constexpr double kCommandKeepAlive = 0.5;  // [s] longest interval between commands
  bool have_sent_command_ = false;
  SpoolCommandOut last_command_;
  ros::Time last_command_state_;  // arrival of the spooler state the last command answered
  ros::Time last_command_sent_;

  ros::Publisher command_pub_;
  ros::Publisher led_pub_;
  ros::Publisher trigger_pub_;
  ros::Publisher profile_pub_;
  ros::Publisher marker_pub_;
  ros::Subscriber spooler_sub_;
  ros::Subscriber altimeter_sub_;
  ros::Subscriber sample_sub_;
  ros::Subscriber odom_sub_;
  ros::Subscriber ice_pick_sub_;
  ros::Subscriber dvl_sub_;
  ros::ServiceServer manual_srv_;
  ros::Timer timer_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Time last_geometry_stamp_;  // of the last spooler -> sonde transform sent
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  ros::Timer diagnostics_timer_;
  std::unique_ptr<actionlib::SimpleActionServer<endurance_msgs::ProfileAction>> server_;
};

}  // namespace endurance_sonde
