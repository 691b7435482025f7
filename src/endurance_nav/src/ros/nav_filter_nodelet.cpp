// endurance_nav/NavFilterNodelet: thin ROS wrapper of the NavFilter core.
//
// Subscribes  imu/data (sensor_msgs/Imu), dvl/data (endurance_msgs/Dvl), depth/fwd/pressure and
//             depth/aft/pressure (sensor_msgs/FluidPressure), usbl/fix (endurance_msgs/UsblFix).
// Publishes   nav/odom (nav_msgs/Odometry in map, at the AHRS rate, with covariance), tf
//             map -> odom -> base_link, nav/status (endurance_msgs/NavStatus), nav/usbl_accepted
//             and nav/usbl_rejected (geometry_msgs/PoseWithCovarianceStamped: the vehicle position
//             each decided fix implies), /diagnostics.
// Mounting    from tf (base_link -> sensor frames; map -> usbl_transponder, or map -> each frame of
//             ~transponders {id: frame} when several transponders are deployed) at start, waiting
//             up to ~tf_wait seconds without blocking, then from the ~mounting/* parameters (URDF
//             defaults) for whatever tf did not provide.
// Restarts    ~checkpoint_file is written every ~checkpoint_period seconds and on shutdown
//             (atomic rename); at start a checkpoint younger than ~resume_max_age is resumed with
//             its covariance inflated for the time lost.
#include "endurance_nav/nav_filter.h"
#include "endurance_nav/ros_interface.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/update_functions.h>
#include <endurance_common/ros_params.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>

namespace endurance_nav {

class NavFilterRos {
 public:
  /// Reads its parameters from `params` (throws endurance_common::ParamError on a bad one).
  NavFilterRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name,
               endurance_common::ParamReader* params)
      : nh_(nh), pnh_(pnh), name_(name), mounting_(defaultMounting()), updater_(nh, pnh) {
    config_ = loadConfig(*params, &mounting_, &frames_);
    const NodeletParams p = loadNodeletParams(*params);
    publish_tf_ = p.publish_tf;
    use_tf_mounting_ = p.use_tf_mounting;
    tf_wait_ = p.tf_wait;
    checkpoint_file_ = p.checkpoint_file;
    checkpoint_period_ = p.checkpoint_period;
    resume_max_age_ = p.resume_max_age;
    orientation_sigma_ = p.orientation_sigma;
    rate_sigma_ = p.rate_sigma;
    status_rate_ = p.status_rate;
    odom_decimation_ = p.odom_decimation;
    params->markRead("diagnostic_period");  // read by diagnostic_updater::Updater

    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("nav/odom", 50);
    status_pub_ = nh_.advertise<endurance_msgs::NavStatus>("nav/status", 5, true);
    accepted_pub_ =
        nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("nav/usbl_accepted", 20);
    rejected_pub_ =
        nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("nav/usbl_rejected", 20);

    updater_.setHardwareID("endurance_nav");
    updater_.add(name_ + " filter", this, &NavFilterRos::diagnose);
    imu_freq_ = std::make_unique<diagnostic_updater::FrequencyStatus>(
        diagnostic_updater::FrequencyStatusParam(&imu_min_rate_, &imu_max_rate_, 0.2, 5));
    updater_.add(*imu_freq_);

    if (use_tf_mounting_) {
      tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
      tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh_);
      start_wall_ = ros::WallTime::now();
      start_timer_ = nh_.createWallTimer(ros::WallDuration(0.2), &NavFilterRos::tryStart, this);
    } else {
      start();
    }
    // Status and checkpoints run on the node's clock (sim time in simulation and bag replay), so
    // their periods mean the same at any real-time factor.
    status_timer_ =
        nh_.createTimer(ros::Duration(1.0 / status_rate_), &NavFilterRos::statusTimer, this);
    if (!checkpoint_file_.empty()) {
      checkpoint_timer_ =
          nh_.createTimer(ros::Duration(checkpoint_period_), &NavFilterRos::checkpointTimer, this);
    }
    // Subscribe last: a nodelet's callbacks run on the manager's worker threads as soon as a
    // subscription exists, so everything they touch must be built first.
    imu_sub_ = nh_.subscribe("imu/data", 200, &NavFilterRos::imuCallback, this);
    dvl_sub_ = nh_.subscribe("dvl/data", 50, &NavFilterRos::dvlCallback, this);
    fwd_sub_ = nh_.subscribe<sensor_msgs::FluidPressure>(
        "depth/fwd/pressure", 50,
        [this](const sensor_msgs::FluidPressureConstPtr& m) { pressure(*m, 0); });
    aft_sub_ = nh_.subscribe<sensor_msgs::FluidPressure>(
        "depth/aft/pressure", 50,
        [this](const sensor_msgs::FluidPressureConstPtr& m) { pressure(*m, 1); });
    usbl_sub_ = nh_.subscribe("usbl/fix", 20, &NavFilterRos::usblCallback, this);
  }

  ~NavFilterRos() {
    start_timer_.stop();
    checkpoint_timer_.stop();
    writeCheckpointNow();  // on shutdown: the restarted filter resumes from here
  }

 private:
  void tryStart(const ros::WallTimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (filter_) return;
    Mounting m = mounting_;
    const std::string missing = lookupMounting(*tf_buffer_, frames_, &m);
    const bool waited = (ros::WallTime::now() - start_wall_).toSec() >= tf_wait_;
    if (!missing.empty() && !waited) return;
    if (!missing.empty()) {
      ROS_WARN("%s: no tf for %s after %.1f s; using the ~mounting/* parameters for them",
               name_.c_str(), missing.c_str(), tf_wait_);
    }
    if (m.transponders.size() < frames_.transponders.size()) {
      std::string ids;
      for (const auto& [id, frame] : frames_.transponders) {
        const bool found = std::any_of(m.transponders.begin(), m.transponders.end(),
                                       [&](const Transponder& t) { return t.id == id; });
        if (!found) ids += (ids.empty() ? "" : ", ") + id + " (" + frame + ")";
      }
      ROS_ERROR("%s: no position for transponder %s: its fixes are rejected", name_.c_str(),
                ids.c_str());
    }
    mounting_ = m;
    applyMounting(mounting_, &config_);
    startLocked();
    start_timer_.stop();
  }

  void start() {
    std::lock_guard<std::mutex> lock(mutex_);
    startLocked();
  }

  void startLocked() {
    filter_ = std::make_unique<NavFilter>(config_);
    if (checkpoint_file_.empty()) return;
    std::ifstream exists(checkpoint_file_);
    if (!exists.good()) return;
    Checkpoint c;
    std::string error;
    if (!readCheckpoint(checkpoint_file_, &c, &error)) {
      ROS_ERROR("%s: ignoring checkpoint: %s", name_.c_str(), error.c_str());
      return;
    }
    pending_restore_ = std::make_unique<Checkpoint>(c);
  }

  void imuCallback(const sensor_msgs::ImuConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    imu_freq_->tick();
    if (!filter_) return;
    const ImuSample s = toCore(*msg, mounting_.imu);
    if (pending_restore_) {
      const double age = s.stamp - pending_restore_->stamp;
      if (age >= 0.0 && age <= resume_max_age_) {
        filter_->restore(*pending_restore_, s.stamp);
        resumed_until_ = s.stamp + 10.0;
        ROS_WARN("%s: resumed from checkpoint %.1f s old", name_.c_str(), age);
      } else {
        ROS_WARN("%s: checkpoint is %.1f s old (limit %.0f s): starting fresh", name_.c_str(), age,
                 resume_max_age_);
      }
      pending_restore_.reset();
    }
    filter_->addImu(s);
    publishReports();
    if (++imu_count_ % static_cast<unsigned>(odom_decimation_) != 0) return;
    const NavState state = filter_->state();
    if (!state.position.allFinite()) return;
    odom_pub_.publish(toOdometry(state, frames_, orientation_sigma_ * orientation_sigma_,
                                 rate_sigma_ * rate_sigma_));
    // Two AHRS samples can carry the same stamp (arrival time on a coarse /clock in a fast
    // simulation); tf keeps one transform per stamp, so only newer states are broadcast.
    if (publish_tf_ && msg->header.stamp > last_tf_stamp_) {
      tf_broadcaster_.sendTransform({mapToOdom(state, frames_), odomToBase(state, frames_)});
      last_tf_stamp_ = msg->header.stamp;
    }
  }

  void dvlCallback(const endurance_msgs::DvlConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (filter_) filter_->addDvl(toCore(*msg));
  }

  void pressure(const sensor_msgs::FluidPressure& msg, int sensor) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (filter_) filter_->addPressure(toCore(msg, sensor));
  }

  void usblCallback(const endurance_msgs::UsblFixConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!filter_) return;
    UsblFix fix;
    if (!toCore(*msg, &fix)) {
      ++usbl_invalid_;
      return;
    }
    filter_->addUsbl(fix);
    publishReports();
  }

  void publishReports() {
    const double z = filter_->state().position.z();
    for (const auto& r : filter_->takeFixReports()) {
      if (r.verdict == FixVerdict::kAccepted) {
        accepted_pub_.publish(toFixPose(r, frames_, z));
      } else if (r.verdict != FixVerdict::kPending) {
        rejected_pub_.publish(toFixPose(r, frames_, z));
        last_reject_reason_ = verdictName(r.verdict);
      }
    }
  }

  void statusTimer(const ros::TimerEvent&) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const bool started = filter_ && filter_->initialized();
      const NavState state = started ? filter_->state() : NavState();
      status_pub_.publish(
          toStatus(state, frames_, started, started && state.stamp < resumed_until_));
    }
    updater_.update();
  }

  void checkpointTimer(const ros::TimerEvent&) { writeCheckpointNow(); }

  void writeCheckpointNow() {
    if (checkpoint_file_.empty()) return;
    Checkpoint c;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!filter_ || !filter_->initialized() || pending_restore_) return;
      c = filter_->checkpoint();
    }
    std::string error;
    if (!writeCheckpoint(checkpoint_file_, c, &error)) {
      ROS_ERROR_THROTTLE(10.0, "%s: %s", name_.c_str(), error.c_str());
      ++checkpoint_failures_;
    }
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!filter_ || !filter_->initialized()) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "initialising");
      return;
    }
    const NavState s = filter_->state();
    const NavStatus& st = s.status;
    const double drift = largerSigma(s.position_covariance);
    if (!s.position.allFinite()) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "estimate not finite");
    } else if (st.depth_fault[0] != DepthFault::kNone && st.depth_fault[1] != DepthFault::kNone) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "both depth sensors failing");
    } else if (st.accel_only) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no DVL lock: accelerometers only");
    } else if (st.depth_fault[0] != DepthFault::kNone || st.depth_fault[1] != DepthFault::kNone) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "one depth sensor flagged");
    } else {
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK,
                   st.aided ? "USBL aided" : "dead reckoning");
    }
    stat.add("dvl_lock", st.dvl_lock);
    stat.add("time_since_dvl [s]", st.time_since_dvl);
    stat.add("dvl_rejected", st.dvl_rejected);
    stat.add("depth_fwd", depthFaultName(st.depth_fault[0]));
    stat.add("depth_aft", depthFaultName(st.depth_fault[1]));
    stat.add("usbl_accepted", st.fixes_accepted);
    stat.add("usbl_rejected_gate", st.fixes_rejected_gate);
    stat.add("usbl_rejected_bias", st.fixes_rejected_bias);
    stat.add("usbl_rejected_zone", st.fixes_rejected_zone);
    stat.add("usbl_rejected_other", st.fixes_rejected_other);
    stat.add("usbl_invalid_from_device", usbl_invalid_);
    stat.add("last_reject_reason", last_reject_reason_);
    stat.add("estimated_drift [m]", drift);
    stat.add("distance_travelled [m]", st.distance_travelled);
    stat.add("heading_error [deg]", st.heading_error * 180.0 / M_PI);
    stat.add("heading_error_sigma [deg]", st.heading_error_sigma * 180.0 / M_PI);
    stat.add("dvl_scale_error [%]", 100.0 * st.scale_error);
    stat.add("dvl_scale_error_sigma [%]", 100.0 * st.scale_error_sigma);
    stat.add("checkpoint_file", checkpoint_file_);
    stat.add("checkpoint_failures", checkpoint_failures_);
  }

  ros::NodeHandle nh_, pnh_;
  std::string name_;
  NavFilterConfig config_;
  Mounting mounting_;
  RosFrames frames_;
  std::mutex mutex_;
  std::unique_ptr<NavFilter> filter_;
  std::unique_ptr<Checkpoint> pending_restore_;
  double resumed_until_ = -1.0;
  bool publish_tf_ = true;
  bool use_tf_mounting_ = true;
  double tf_wait_ = 5.0;
  std::string checkpoint_file_;
  ros::Time last_tf_stamp_;
  double checkpoint_period_ = 1.0;
  double resume_max_age_ = 600.0;
  double orientation_sigma_ = 0.01;
  double rate_sigma_ = 0.005;
  double status_rate_ = 1.0;
  int odom_decimation_ = 1;
  unsigned imu_count_ = 0;
  unsigned usbl_invalid_ = 0;
  unsigned checkpoint_failures_ = 0;
  std::string last_reject_reason_ = "none";
  double imu_min_rate_ = 10.0, imu_max_rate_ = 1000.0;
  ros::WallTime start_wall_;
  ros::Publisher odom_pub_, status_pub_, accepted_pub_, rejected_pub_;
  ros::Subscriber imu_sub_, dvl_sub_, fwd_sub_, aft_sub_, usbl_sub_;
  ros::WallTimer start_timer_;
  ros::Timer status_timer_, checkpoint_timer_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  diagnostic_updater::Updater updater_;
  std::unique_ptr<diagnostic_updater::FrequencyStatus> imu_freq_;
};

class NavFilterNodelet : public nodelet::Nodelet {
 private:
  // Invalid parameters stop the start visibly: an ERROR diagnostic, a FATAL log and the exception
  // thrown on, so the manager reports the load as failed and the loader process exits non-zero
  // (roslaunch's respawn / required act) instead of a loaded nodelet that does nothing.
  void onInit() override {
    try {
      endurance_common::ParamReader params =
          endurance_common::privateParams(getPrivateNodeHandle());
      wrapper_ = std::make_unique<NavFilterRos>(getNodeHandle(), getPrivateNodeHandle(), getName(),
                                                &params);
      endurance_common::warnUnread(params, getName());
    } catch (const std::exception& e) {
      endurance_common::failStartup(getName(), "endurance_nav", e);
    }
  }
  std::unique_ptr<NavFilterRos> wrapper_;
};

}  // namespace endurance_nav

PLUGINLIB_EXPORT_CLASS(endurance_nav::NavFilterNodelet, nodelet::Nodelet)
