// Upward camera: cv::VideoCapture (V4L2 device, GStreamer pipeline or video file) ->
// image_transport camera publisher camera_up/image_raw + camera_up/camera_info (from a
// calibration YAML through camera_info_manager). A worker thread with a stop flag grabs
// frames; a video file is paced at its own frame rate (or `fps`), and loops if `loop`.
//
// Parameters (private): source (string, required), camera_info_url (string, ""),
//   camera_name (string, "camera_up"), frame_id ("camera_up_optical_frame"), width/height
//   (int, 0 = as delivered), fps (double, 0 = device/file rate, [0, 240]), latency [s] (0),
//   loop (bool, true for files), topic_ns ("camera_up"), expected_rate [Hz] (30).
#include <camera_info_manager/camera_info_manager.h>
#include <cv_bridge/cv_bridge.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/update_functions.h>
#include <image_transport/image_transport.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <memory>
#include <mutex>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <thread>

#include "endurance_common/params.h"
#include "endurance_common/ros_params.h"
#include "endurance_driver/camera_source.h"

namespace endurance_driver {

class CameraNodelet : public nodelet::Nodelet {
 public:
  ~CameraNodelet() override {
    stop_ = true;
    if (worker_.joinable()) {
      worker_.join();
    }
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    endurance_common::ParamReader params = endurance_common::privateParams(pnh);
    std::string ns;
    try {
      source_ = classifyVideoSource(params.text("source", ""));
      frame_id_ = params.frame("frame_id", "camera_up_optical_frame");
      camera_name_ = params.text("camera_name", "camera_up");
      info_url_ = params.text("camera_info_url", "");
      width_ = static_cast<int>(params.integer("width", 0, 0, 8192));
      height_ = static_cast<int>(params.integer("height", 0, 0, 8192));
      fps_ = params.number("fps", 0.0, 0.0, 240.0, "Hz");
      latency_ = params.number("latency", 0.0, 0.0, 10.0, "s");
      const double rate = params.number("expected_rate", 30.0, 0.1, 240.0, "Hz");
      min_rate_ = 0.8 * rate;
      max_rate_ = 1.2 * rate;
      loop_ = params.flag("loop", true);
      ns = params.text("topic_ns", "camera_up");
    } catch (const std::exception& e) {
      endurance_common::failStartup(getName(), "camera " + camera_name_, e);
    }
    endurance_common::warnUnread(params, getName());
    ros::NodeHandle cam_nh(nh, ns);
    info_manager_ =
        std::make_unique<camera_info_manager::CameraInfoManager>(cam_nh, camera_name_, info_url_);
    if (!info_url_.empty() && !info_manager_->isCalibrated()) {
      NODELET_WARN("%s: camera_info_url '%s' did not give a calibration", getName().c_str(),
                   info_url_.c_str());
    }
    it_ = std::make_unique<image_transport::ImageTransport>(cam_nh);
    pub_ = it_->advertiseCamera("image_raw", 2);
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    updater_->setHardwareID(camera_name_ + " " + source_.text);
    freq_ = std::make_unique<diagnostic_updater::FrequencyStatus>(
        diagnostic_updater::FrequencyStatusParam(&min_rate_, &max_rate_, 0.0, 10),
        camera_name_ + " frame rate");
    updater_->add(*freq_);
    updater_->add(camera_name_ + " capture", this, &CameraNodelet::diagnose);
    worker_ = std::thread(&CameraNodelet::run, this);
  }

  bool openCapture(cv::VideoCapture& cap) {
    bool ok = false;
    switch (source_.kind) {
      case VideoSource::Kind::kDeviceIndex:
        ok = cap.open(source_.index, cv::CAP_V4L2);
        break;
      case VideoSource::Kind::kDevicePath:
        ok = cap.open(source_.text, cv::CAP_V4L2);
        break;
      case VideoSource::Kind::kGstreamer:
        ok = cap.open(source_.text, cv::CAP_GSTREAMER);
        break;
      case VideoSource::Kind::kFile:
        ok = cap.open(source_.text);
        break;
    }
    if (ok && width_ > 0 && height_ > 0) {
      cap.set(cv::CAP_PROP_FRAME_WIDTH, width_);
      cap.set(cv::CAP_PROP_FRAME_HEIGHT, height_);
    }
    if (ok && fps_ > 0.0 && source_.kind != VideoSource::Kind::kFile) {
      cap.set(cv::CAP_PROP_FPS, fps_);
    }
    return ok;
  }

  void run() {
    cv::VideoCapture cap;
    cv::Mat frame;
    ros::WallTime next_frame = ros::WallTime::now();
    while (!stop_ && ros::ok()) {
      if (!cap.isOpened()) {
        opened_ = openCapture(cap);
        if (!opened_) {
          ++open_failures_;
          NODELET_WARN_THROTTLE(10.0, "%s: cannot open '%s' (retrying)", getName().c_str(),
                                source_.text.c_str());
          ros::WallDuration(1.0).sleep();
          updater_->update();
          continue;
        }
      }
      if (!cap.read(frame) || frame.empty()) {
        if (source_.kind == VideoSource::Kind::kFile && loop_) {
          cap.set(cv::CAP_PROP_POS_FRAMES, 0);
          if (!cap.read(frame) || frame.empty()) {
            cap.release();
          }
        } else if (source_.kind == VideoSource::Kind::kFile) {
          NODELET_INFO_ONCE("%s: end of video file", getName().c_str());
          ros::WallDuration(0.1).sleep();
          updater_->update();
          continue;
        } else {
          ++grab_failures_;
          cap.release();  // device unplugged: reopen
          continue;
        }
        if (frame.empty()) {
          continue;
        }
      }
      const ros::Time arrival = ros::Time::now();
      if (source_.kind == VideoSource::Kind::kFile) {
        // A file has no device clock: pace it at its own rate.
        const double rate = fps_ > 0.0 ? fps_ : cap.get(cv::CAP_PROP_FPS);
        next_frame += ros::WallDuration(1.0 / (rate > 0.0 && rate < 1000.0 ? rate : 30.0));
        const ros::WallTime now = ros::WallTime::now();
        if (next_frame > now) {
          (next_frame - now).sleep();
        } else {
          next_frame = now;
        }
      }
      publish(frame, arrival);
      updater_->update();
    }
  }

  void publish(const cv::Mat& frame, const ros::Time& arrival) {
    ++frames_;
    freq_->tick();
    if (pub_.getNumSubscribers() == 0) {
      return;  // nothing to convert for
    }
    std_msgs::Header header;
    const double t = arrival.toSec() - latency_;
    header.stamp = t > 0.0 ? ros::Time(t) : arrival;
    header.frame_id = frame_id_;
    const char* encoding = frame.channels() == 1 ? "mono8" : "bgr8";
    const sensor_msgs::ImagePtr img = cv_bridge::CvImage(header, encoding, frame).toImageMsg();
    sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo(info_manager_->getCameraInfo()));
    info->header = header;
    if (info->width == 0 || info->height == 0) {
      info->width = static_cast<std::uint32_t>(frame.cols);
      info->height = static_cast<std::uint32_t>(frame.rows);
    }
    pub_.publish(img, info);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    if (!opened_) {
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "cannot open %s",
                    source_.text.c_str());
    } else {
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "capturing");
    }
    stat.add("source", source_.text);
    stat.add("frames", frames_.load());
    stat.add("grab failures", grab_failures_.load());
    stat.add("open failures", open_failures_.load());
    stat.add("calibrated", info_manager_->isCalibrated());
  }

  VideoSource source_;
  std::string frame_id_;
  std::string camera_name_;
  std::string info_url_;
  int width_ = 0;
  int height_ = 0;
  double fps_ = 0.0;      // [Hz]
  double latency_ = 0.0;  // [s]
  bool loop_ = true;
  double min_rate_ = 24.0;  // [Hz]
  double max_rate_ = 36.0;  // [Hz]
  std::unique_ptr<camera_info_manager::CameraInfoManager> info_manager_;
  std::unique_ptr<image_transport::ImageTransport> it_;
  image_transport::CameraPublisher pub_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  std::unique_ptr<diagnostic_updater::FrequencyStatus> freq_;
  std::thread worker_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> opened_{false};
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<std::uint64_t> grab_failures_{0};
  std::atomic<std::uint64_t> open_failures_{0};
};

}  // namespace endurance_driver

PLUGINLIB_EXPORT_CLASS(endurance_driver::CameraNodelet, nodelet::Nodelet)
