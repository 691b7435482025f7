// bottom_camera: the sonde's simulated bottom camera. On each picture trigger of the profiler
// (sonde/image_trigger) it renders the lake floor under the sonde's true position
// (sim/sonde_truth, from device_emulators), lit when the profiler's LED (sonde/led) is on, and
// publishes sonde/camera/image_raw (mono8) + sonde/camera/camera_info stamped with the trigger,
// in the profiler's sonde_camera_optical_frame (z down, image x along the vehicle's heading from
// sim/ground_truth).
// There is no camera protocol to emulate here: a triggered still camera, as on the sonde.
//
// Parameters (private): world_file (required), frame_id ("sonde_camera_optical_frame"),
//   camera_offset [m] (0.3: the lens below the sonde's pressure port, at the altimeter face),
//   width, height [px], horizontal_fov [rad], led_gain, led_beam_exponent, attenuation [1/m],
//   ambient, noise [counts], texture_scale [m] (see BottomCameraSpec), seed.
#include <geometry_msgs/PointStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Header.h>
#include <tf2/utils.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "endurance_common/ros_params.h"
#include "endurance_sim/camera/bottom_camera_renderer.h"

namespace endurance_sim {
namespace {

class BottomCameraNode {
 public:
  BottomCameraNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

  // Throws naming the parameter and its range.
  void init() {
    endurance_common::ParamReader params = endurance_common::privateParams(pnh_);
    const std::string world_file =
        params.requiredText("world_file", "a path to the lake world YAML");
    // The ranges of BottomCameraSpec::validate().
    camera::BottomCameraSpec spec;
    spec.width = static_cast<int>(params.integer("width", spec.width, 16, 8192));
    spec.height = static_cast<int>(params.integer("height", spec.height, 16, 8192));
    spec.horizontal_fov = params.number("horizontal_fov", spec.horizontal_fov, 0.1, 2.6, "rad");
    spec.led_gain = params.number("led_gain", spec.led_gain, 0.0, 100.0);
    spec.led_beam_exponent = params.number("led_beam_exponent", spec.led_beam_exponent, 0.0, 50.0);
    spec.attenuation = params.number("attenuation", spec.attenuation, 0.0, 10.0, "1/m");
    spec.ambient = params.number("ambient", spec.ambient, 0.0, 1.0);
    spec.noise = params.number("noise", spec.noise, 0.0, 100.0, "counts");
    spec.texture_scale = params.number("texture_scale", spec.texture_scale, 0.01, 100.0, "m");
    camera_offset_ = params.number("camera_offset", camera_offset_, 0.0, 2.0, "m");
    frame_id_ = params.frame("frame_id", "sonde_camera_optical_frame");
    const long seed = params.integer("seed", 1, 0, 1L << 31);
    const std::string error = spec.validate();
    if (!error.empty()) {
      throw std::invalid_argument(error + " (private parameter of the same name)");
    }
    world_ = std::make_unique<LakeWorld>(LakeWorld::load(world_file));
    renderer_ = std::make_unique<camera::BottomCameraRenderer>(spec, *world_,
                                                               static_cast<std::uint32_t>(seed));
    image_pub_ = nh_.advertise<sensor_msgs::Image>("sonde/camera/image_raw", 5);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("sonde/camera/camera_info", 5);
    truth_sub_ = nh_.subscribe("sim/sonde_truth", 5, &BottomCameraNode::onTruth, this);
    // The sonde hangs aligned with the vehicle: the image's x axis is the vehicle's heading.
    vehicle_sub_ = nh_.subscribe("sim/ground_truth", 1, &BottomCameraNode::onVehicle, this);
    led_sub_ = nh_.subscribe("sonde/led", 5, &BottomCameraNode::onLed, this);
    trigger_sub_ = nh_.subscribe("sonde/image_trigger", 20, &BottomCameraNode::onTrigger, this);
    ROS_INFO("bottom_camera: %dx%d, %.2f rad wide, on sonde/image_trigger", spec.width, spec.height,
             spec.horizontal_fov);
    endurance_common::warnUnread(params, "bottom_camera");
  }

 private:
  void onTruth(const geometry_msgs::PointStamped::ConstPtr& msg) {
    port_ = Eigen::Vector3d(msg->point.x, msg->point.y, msg->point.z);
    have_truth_ = true;
  }

  void onVehicle(const nav_msgs::Odometry::ConstPtr& msg) {
    yaw_ = tf2::getYaw(msg->pose.pose.orientation);
  }

  void onLed(const std_msgs::Bool::ConstPtr& msg) { led_on_ = msg->data; }

  void onTrigger(const std_msgs::Header::ConstPtr& trigger) {
    if (!have_truth_) {
      ROS_WARN_THROTTLE(5.0, "bottom_camera: trigger before any sim/sonde_truth: no picture");
      return;
    }
    const Eigen::Vector3d lens = port_ - Eigen::Vector3d(0.0, 0.0, camera_offset_);
    const cv::Mat frame = renderer_->render(lens, yaw_, led_on_);
    sensor_msgs::Image image;
    image.header.stamp = trigger->stamp;
    image.header.frame_id = frame_id_;
    image.height = static_cast<std::uint32_t>(frame.rows);
    image.width = static_cast<std::uint32_t>(frame.cols);
    image.encoding = "mono8";
    image.is_bigendian = 0;
    image.step = static_cast<std::uint32_t>(frame.cols);
    image.data.assign(frame.data, frame.data + frame.total());
    const camera::BottomCameraIntrinsics k = renderer_->intrinsics();
    sensor_msgs::CameraInfo info;
    info.header = image.header;
    info.height = image.height;
    info.width = image.width;
    info.distortion_model = "plumb_bob";
    info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
    info.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
    info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    info.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
    image_pub_.publish(image);
    info_pub_.publish(info);
  }

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::unique_ptr<LakeWorld> world_;
  std::unique_ptr<camera::BottomCameraRenderer> renderer_;
  ros::Publisher image_pub_;
  ros::Publisher info_pub_;
  ros::Subscriber truth_sub_;
  ros::Subscriber vehicle_sub_;
  ros::Subscriber led_sub_;
  ros::Subscriber trigger_sub_;
  std::string frame_id_;
  double camera_offset_ = 0.3;  // [m]
  Eigen::Vector3d port_ = Eigen::Vector3d::Zero();
  bool have_truth_ = false;
  bool led_on_ = false;
  double yaw_ = 0.0;  // [rad] ENU heading of the vehicle
};

}  // namespace
}  // namespace endurance_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "bottom_camera");
  endurance_sim::BottomCameraNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  try {
    node.init();
  } catch (const std::exception& e) {
    try {
      endurance_common::failStartup(ros::this_node::getName(), "simulated sonde camera", e);
    } catch (const std::exception&) {
      return 1;  // logged and on /diagnostics
    }
  }
  ros::spin();
  return 0;
}
