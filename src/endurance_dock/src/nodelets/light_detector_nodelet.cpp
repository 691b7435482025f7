// Light detector nodelet: upward camera image (+ camera_info) in through image_transport,
// endurance_msgs/LightTarget out, and a debug image (candidates red, target blue) published only
// while someone subscribes, and camera_frustum (visualization_msgs/Marker in the image frame,
// latched, at most 1 Hz). A thin wrapper over CandidateExtractor and LightTracker. With fresh
// imu/data (angular rates, taken in base_link) and nav/odom (depth, twist in base_link) the
// tracker is given the camera's motion and the ranges to the lamp and the ice, and gates around
// each track's predicted image motion; without them it gates match_gate (10 deg) as the paper.

#include <cv_bridge/cv_bridge.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/update_functions.h>
#include <dynamic_reconfigure/server.h>
#include <endurance_dock/LightDetectorConfig.h>
#include <endurance_msgs/LightTarget.h>
#include <image_transport/image_transport.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <sensor_msgs/Imu.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <visualization_msgs/Marker.h>
#include <pluginlib/class_list_macros.hpp>

#include <opencv2/imgproc.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "endurance_common/ros_params.h"
#include "endurance_dock/camera_model.h"
#include "endurance_dock/candidate_extractor.h"
#include "endurance_dock/light_tracker.h"
#include "endurance_dock/ros/camera_info.h"
#include "endurance_dock/ros/markers.h"

namespace endurance_dock {

class LightDetectorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      start();
    } catch (const std::exception& e) {
      endurance_common::failStartup(getName(), "upward camera light detector", e);
    }
  }

  // Reads and checks the parameters, builds the extractor and the tracker, wires the topics.
  // Throws naming the parameter and its range on an invalid one.
  void start() {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    using endurance_common::Range;
    endurance_common::ParamReader params = endurance_common::privateParams(pnh);
    // The ranges of ExtractorParams::validate() and TrackerParams::validate().
    ExtractorParams ep;
    ep.threshold = static_cast<int>(params.integer("threshold", ep.threshold, 1, 255));
    ep.adaptive_offset =
        static_cast<int>(params.integer("adaptive_offset", ep.adaptive_offset, 0, 255));
    ep.min_area = params.number("min_area", ep.min_area, 1.0, 1e7, "px^2");
    ep.max_area = params.number("max_area", ep.max_area, ep.min_area, 1e8, "px^2");
    ep.min_roundness = params.number("min_roundness", ep.min_roundness, 0.0, 1.0);
    ep.min_contrast = params.number("min_contrast", ep.min_contrast, 0.0, 255.0, "grey");
    ep.max_candidates =
        static_cast<int>(params.integer("max_candidates", ep.max_candidates, 1, 4096));
    TrackerParams tp;
    tp.history_span = params.number("history_span", tp.history_span, 0.5, 60.0, "s");
    tp.history_capacity =
        static_cast<int>(params.integer("history_capacity", tp.history_capacity, 8, 4096));
    tp.match_gate = params.number("match_gate", tp.match_gate, Range::aboveTo(0.0, M_PI), "rad");
    tp.max_size_ratio = params.number("max_size_ratio", tp.max_size_ratio, 1.0, 100.0);
    tp.min_run = params.number("min_run", tp.min_run, 0.0, 1.0, "s");
    tp.score_threshold =
        static_cast<int>(params.integer("score_threshold", tp.score_threshold, 1, 1000));
    tp.max_tracks = static_cast<int>(params.integer("max_tracks", tp.max_tracks, 1, 1024));
    tp.max_age = params.number("max_age", tp.max_age, 0.05, 10.0, "s");
    tp.motion_gate = params.number("motion_gate", tp.motion_gate, Range::aboveTo(0.0, M_PI), "rad");
    tp.motion_gate_fraction =
        params.number("motion_gate_fraction", tp.motion_gate_fraction, 0.0, 5.0);
    // Motion prediction: the lamp's and the ice's depth, the camera above base_link.
    use_motion_ = params.flag("motion/enabled", true);
    light_depth_ = params.number("motion/light_depth", light_depth_, -10.0, 10.0, "m");
    ice_depth_ = params.number("motion/ice_depth", ice_depth_, 0.0, 50.0, "m");
    camera_height_ = params.number("motion/camera_height", camera_height_, -5.0, 5.0, "m");
    motion_timeout_ = params.number("motion/timeout", motion_timeout_, Range::aboveTo(0.0, 10.0), "s");
    extractor_ = std::make_unique<CandidateExtractor>(ep);
    tracker_ = std::make_unique<LightTracker>(tp);
    // Diagnostics: image rate, rejected images, and what the tracker holds.
    min_rate_ = params.number("diagnostics/min_rate", 5.0, Range::aboveTo(0.0, 1000.0), "Hz");
    max_rate_ = params.number("diagnostics/max_rate", 60.0, min_rate_, 1000.0, "Hz");
    // Thresholds under dynamic_reconfigure, starting from the parameters read above; the
    // server reads and writes its own keys (the ones above) in this namespace.
    for (const auto& description : LightDetectorConfig::__getParamDescriptions__()) {
      params.markRead(description->name);
    }
    reconfigure_ =
        std::make_unique<dynamic_reconfigure::Server<LightDetectorConfig>>(reconfigure_mutex_, pnh);
    LightDetectorConfig initial;
    initial.threshold = ep.threshold;
    initial.adaptive_offset = ep.adaptive_offset;
    initial.min_area = ep.min_area;
    initial.max_area = ep.max_area;
    initial.min_roundness = ep.min_roundness;
    initial.min_contrast = ep.min_contrast;
    initial.match_gate = tp.match_gate;
    initial.max_size_ratio = tp.max_size_ratio;
    initial.score_threshold = tp.score_threshold;
    {
      std::lock_guard<boost::recursive_mutex> lock(reconfigure_mutex_);
      reconfigure_->updateConfig(initial);
    }
    reconfigure_->setCallback(
        [this](LightDetectorConfig& config, uint32_t) { onReconfigure(config); });
    // The updater reads ~diagnostic_period itself.
    params.markRead("diagnostic_period");
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    updater_->setHardwareID("upward camera light detector");
    rate_status_ = std::make_unique<diagnostic_updater::FrequencyStatus>(
        diagnostic_updater::FrequencyStatusParam(&min_rate_, &max_rate_, 0.1, 10));
    updater_->add(*rate_status_);
    updater_->add("tracker", [this](diagnostic_updater::DiagnosticStatusWrapper& st) {
      std::lock_guard<std::mutex> lock(mutex_);
      st.summary(bad_images_ == 0 ? diagnostic_msgs::DiagnosticStatus::OK
                                  : diagnostic_msgs::DiagnosticStatus::WARN,
                 last_found_ ? "blinking light identified" : "no blinking light");
      st.add("images", images_);
      st.add("images rejected", bad_images_);
      st.add("candidates (last image)", candidates_.size());
      st.add("tracks", tracker_->numTracks());
      st.add("threshold in use", extractor_->lastThreshold());
    });
    diag_timer_ = nh.createWallTimer(ros::WallDuration(1.0),
                                     [this](const ros::WallTimerEvent&) { updater_->update(); });
    it_ = std::make_unique<image_transport::ImageTransport>(nh);
    target_pub_ = nh.advertise<endurance_msgs::LightTarget>("light_target", 10);
    debug_pub_ = it_->advertise("light_debug", 1);
    frustum_pub_ = nh.advertise<visualization_msgs::Marker>("camera_frustum", 1, true);
    sub_ = it_->subscribeCamera("image_raw", 2, &LightDetectorNodelet::onImage, this);
    if (use_motion_) {
      imu_sub_ = nh.subscribe<sensor_msgs::Imu>(
          "imu/data", 20, [this](const sensor_msgs::Imu::ConstPtr& m) {
            std::lock_guard<std::mutex> lock(motion_mutex_);
            rate_ = Eigen::Vector3d(m->angular_velocity.x, m->angular_velocity.y,
                                    m->angular_velocity.z);
            imu_time_ = ros::Time::now();
          });
      odom_sub_ = nh.subscribe<nav_msgs::Odometry>(
          "nav/odom", 20, [this](const nav_msgs::Odometry::ConstPtr& m) {
            std::lock_guard<std::mutex> lock(motion_mutex_);
            velocity_ = Eigen::Vector3d(m->twist.twist.linear.x, m->twist.twist.linear.y,
                                        m->twist.twist.linear.z);
            depth_ = -m->pose.pose.position.z;
            odom_time_ = ros::Time::now();
          });
    }
    endurance_common::warnUnread(params, getName());
  }

  void onReconfigure(const LightDetectorConfig& config) {
    std::lock_guard<std::mutex> lock(mutex_);
    ExtractorParams ep = extractor_->params();
    ep.threshold = config.threshold;
    ep.adaptive_offset = config.adaptive_offset;
    ep.min_area = config.min_area;
    ep.max_area = config.max_area;
    ep.min_roundness = config.min_roundness;
    ep.min_contrast = config.min_contrast;
    try {
      extractor_->setParams(ep);
      tracker_->setGates(config.match_gate, config.max_size_ratio, config.score_threshold);
    } catch (const std::invalid_argument& e) {
      NODELET_ERROR("light_detector: reconfigure rejected: %s", e.what());
    }
  }

  void updateCamera(const sensor_msgs::CameraInfo& info) {
    if (have_info_ && info.K == last_info_.K && info.D == last_info_.D &&
        info.width == last_info_.width && info.height == last_info_.height) {
      return;
    }
    const CameraIntrinsics k = intrinsicsFromCameraInfo(info);
    const std::string error = CameraModel::validate(k);
    if (!error.empty()) {
      NODELET_ERROR_THROTTLE(5.0,
                             "light_detector: camera_info rejected (%s); keeping the "
                             "previous camera model",
                             error.c_str());
      return;
    }
    extractor_->setCamera(CameraModel(k));
    tracker_->setCamera(k);
    last_info_ = info;
    have_info_ = true;
  }

  void onImage(const sensor_msgs::ImageConstPtr& image,
               const sensor_msgs::CameraInfoConstPtr& info) {
    std::lock_guard<std::mutex> lock(mutex_);  // against a reconfigure in between
    updateCamera(*info);
    cv_bridge::CvImageConstPtr gray;
    try {
      gray = cv_bridge::toCvShare(image, sensor_msgs::image_encodings::MONO8);
    } catch (const cv_bridge::Exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "light_detector: cannot convert '%s' image: %s",
                             image->encoding.c_str(), e.what());
      ++bad_images_;
      return;
    }
    ++images_;
    rate_status_->tick();
    if (!extractor_->extract(gray->image, &candidates_)) {
      ++bad_images_;
      NODELET_WARN_THROTTLE(5.0, "light_detector: image rejected (too many bright runs)");
    }
    CameraMotion motion;
    if (use_motion_) {
      std::lock_guard<std::mutex> lock(motion_mutex_);
      const ros::Time now = ros::Time::now();
      const bool fresh = !imu_time_.isZero() && !odom_time_.isZero() &&
                         (now - imu_time_).toSec() <= motion_timeout_ &&
                         (now - odom_time_).toSec() <= motion_timeout_;
      // base_link -> optical: x = base +y, y = base -x, z = base +z (the URDF's mount).
      motion.valid = fresh && velocity_.allFinite() && rate_.allFinite() && std::isfinite(depth_);
      motion.vx = velocity_.y();
      motion.vy = -velocity_.x();
      motion.vz = velocity_.z();
      motion.wx = rate_.y();
      motion.wy = -rate_.x();
      motion.wz = rate_.z();
      const double camera_depth = depth_ - camera_height_;
      motion.range = camera_depth - light_depth_;
      motion.ice_range = std::max(0.0, camera_depth - ice_depth_);
      motion.valid = motion.valid && motion.range > 0.0;
    }
    const Target t = tracker_->update(candidates_, image->header.stamp.toSec(),
                                      &extractor_->rejected(), &motion);

    endurance_msgs::LightTarget msg;
    msg.header = image->header;
    msg.found = t.found;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    msg.u = t.found ? t.u : nan;
    msg.v = t.found ? t.v : nan;
    msg.radius = t.found ? t.radius : nan;
    msg.theta_x = t.found ? t.theta_x : nan;
    msg.theta_y = t.found ? t.theta_y : nan;
    msg.score = t.score;
    msg.age = t.found ? t.age : nan;
    msg.threshold = tracker_->params().score_threshold;
    msg.track_id = t.track_id;
    msg.num_candidates = static_cast<uint32_t>(candidates_.size());
    msg.num_tracks = static_cast<uint32_t>(tracker_->numTracks());
    target_pub_.publish(msg);
    last_found_ = t.found;

    publishFrustum(*image, *info);
    if (debug_pub_.getNumSubscribers() == 0) {
      return;  // drawing is the costly part: only on demand
    }
    cv_bridge::CvImage debug;
    debug.header = image->header;
    debug.encoding = sensor_msgs::image_encodings::BGR8;
    cv::cvtColor(gray->image, debug.image, cv::COLOR_GRAY2BGR);
    for (const Candidate& c : candidates_) {
      cv::circle(debug.image, cv::Point(cvRound(c.u), cvRound(c.v)), cvRound(c.radius) + 2,
                 cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
    }
    if (t.found) {
      cv::circle(debug.image, cv::Point(cvRound(t.u), cvRound(t.v)), cvRound(t.radius) + 6,
                 cv::Scalar(255, 0, 0), 2, cv::LINE_AA);
    }
    debug_pub_.publish(debug.toImageMsg());
  }

  // The camera's field of view for rviz: the four corner rays out to kFrustumRange along the
  // optical axis, in the image's frame (camera_up_optical_frame).
  void publishFrustum(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info) {
    if ((!last_frustum_.isZero() && (image.header.stamp - last_frustum_).toSec() < 1.0 &&
         image.header.stamp >= last_frustum_)) {
      return;
    }
    if (!(info.K[0] > 0.0) || !(info.K[4] > 0.0) || info.width == 0 || info.height == 0) {
      return;
    }
    last_frustum_ = image.header.stamp;
    // Lines 0.03 m wide.
    visualization_msgs::Marker m =
        makeMarker(image.header, "camera_frustum", visualization_msgs::Marker::LINE_LIST, 0.03,
                   0.2f, 1.0f, 1.0f, 0.9f);
    const double z = kFrustumRange;
    const double us[] = {0.0, static_cast<double>(info.width)};
    const double vs[] = {0.0, static_cast<double>(info.height)};
    geometry_msgs::Point origin, corner[4];
    int n = 0;
    for (double v : vs) {
      for (double u : us) {
        corner[n].x = (u - info.K[2]) / info.K[0] * z;
        corner[n].y = (v - info.K[5]) / info.K[4] * z;
        corner[n].z = z;
        ++n;
      }
    }
    const int ring[] = {0, 1, 3, 2};
    for (int i = 0; i < 4; ++i) {
      m.points.push_back(origin);
      m.points.push_back(corner[ring[i]]);
      m.points.push_back(corner[ring[i]]);
      m.points.push_back(corner[ring[(i + 1) % 4]]);
    }
    frustum_pub_.publish(m);
  }

  static constexpr double kFrustumRange = 2.0;  // [m] drawn length of the field of view

  std::unique_ptr<CandidateExtractor> extractor_;
  std::unique_ptr<LightTracker> tracker_;
  std::mutex mutex_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  std::unique_ptr<diagnostic_updater::FrequencyStatus> rate_status_;
  ros::WallTimer diag_timer_;
  double min_rate_ = 5.0;   // [Hz]
  double max_rate_ = 60.0;  // [Hz]
  uint64_t images_ = 0;
  uint64_t bad_images_ = 0;
  bool last_found_ = false;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<LightDetectorConfig>> reconfigure_;
  std::unique_ptr<image_transport::ImageTransport> it_;
  image_transport::CameraSubscriber sub_;
  image_transport::Publisher debug_pub_;
  ros::Publisher target_pub_;
  ros::Publisher frustum_pub_;
  ros::Time last_frustum_;
  std::vector<Candidate> candidates_;
  // Camera motion from imu/data and nav/odom.
  bool use_motion_ = true;
  double light_depth_ = -0.5;    // [m] the lamp, above the water in the shaft
  double ice_depth_ = 3.5;       // [m] ice underside around the hole
  double camera_height_ = 0.85;  // [m] camera above base_link
  double motion_timeout_ = 0.5;  // [s] older imu/data or nav/odom: no motion prediction
  std::mutex motion_mutex_;
  ros::Subscriber imu_sub_, odom_sub_;
  Eigen::Vector3d rate_ = Eigen::Vector3d::Zero();      // [rad/s] base_link
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();  // [m/s] base_link
  double depth_ = 0.0;                                  // [m] base_link, positive down
  ros::Time imu_time_, odom_time_;
  sensor_msgs::CameraInfo last_info_;
  bool have_info_ = false;
};

}  // namespace endurance_dock

PLUGINLIB_EXPORT_CLASS(endurance_dock::LightDetectorNodelet, nodelet::Nodelet)
