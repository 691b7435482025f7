// upward_camera: the simulated upward docking camera, live on sim time. A thin wrapper over
// camera::UpwardCameraRenderer.
//
// Subscribes  sim/ground_truth (nav_msgs/Odometry: base_link pose in map, twist in base_link)
// Publishes   camera_up/image_raw (sensor_msgs/Image, mono8) and camera_up/camera_info
//             (sensor_msgs/CameraInfo, the same header), frame ~camera_frame
// tf          ~base_frame -> ~camera_frame once at start for the camera's mount (the URDF's
//             camera_up_optical_frame through robot_state_publisher); ~camera_offset otherwise.
//             The optical axis is taken as base_link +z with the image top toward base_link +x,
//             as the URDF mounts it.
// Parameters  ~world_file (required: the lake world, whose hole and ice draft the camera sees);
//             ~rate [Hz, sim time]; ~calibration_file (camera_calibration YAML, e.g.
//             config/camera_up.yaml) or ~width, ~height, ~fx, ~fy, ~cx, ~cy; ~exposure [s],
//             ~read_noise, ~shot_noise [grey]; the light ~light/depth [m, < 0 above the water],
//             ~light/blink_hz, ~light/blink_phase [cycles], ~light/blink_duty; ~sun_spots,
//             ~reflections, ~seed; ~labels_file: when set, a CSV `stamp,u,v,lit` (one row per
//             image: where the lamp is while it is in the image, lit 1 or 0 for its dark phase;
//             u, v, lit empty where no lamp is in the image), the labels evaluate_tracker reads.
//
// Each frame is rendered with the first ground-truth message at or past the next frame time, with
// that message's state and stamp (so the image stamp is exactly the sim time of the pose it
// shows; at 100 Hz ground truth the frame times jitter by up to 10 ms). The ground truth is
// queued for up to kTruthQueue messages (0.3 s at 100 Hz), so a renderer briefly slower than the
// sim still renders every frame at its own instant, a little late; one further behind skips
// frames rather than falling further behind, and the count is logged. The lake can wait for the
// frames (lake_sim ~pace, pace_camera_lag < 0.3 s): then no frame is ever skipped.
//
// Frames reach the detector directly on camera_up/image_raw in simulation. The camera driver
// (endurance_driver/camera, cv::VideoCapture) serves recorded video and the real camera; the
// sim frames written by render_frames can be replayed through it as an image sequence.

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "endurance_common/ros_params.h"
#include "endurance_sim/camera/upward_camera_renderer.h"
#include "endurance_sim/lake_world.h"

namespace endurance_sim {
namespace {

using camera::CameraPose;
using camera::CameraSpec;
using camera::Frame;
using camera::SceneSpec;
using camera::UpwardCameraRenderer;

// Intrinsics from a camera_calibration_parsers YAML (image_width, image_height, camera_matrix).
void loadCalibration(const std::string& path, CameraSpec* c) {
  YAML::Node y;
  try {
    y = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    throw std::invalid_argument("~calibration_file '" + path + "': " + e.what());
  }
  try {
    c->width = y["image_width"].as<int>();
    c->height = y["image_height"].as<int>();
    const std::vector<double> k = y["camera_matrix"]["data"].as<std::vector<double>>();
    if (k.size() != 9) {
      throw std::invalid_argument("camera_matrix.data must hold 9 numbers");
    }
    c->fx = k[0];
    c->cx = k[2];
    c->fy = k[4];
    c->cy = k[5];
  } catch (const std::exception& e) {
    throw std::invalid_argument("~calibration_file '" + path +
                                "': expected image_width, image_height and camera_matrix.data "
                                "(9 numbers): " +
                                e.what());
  }
}

// [messages] of ground truth held while a frame renders: 0.3 s at 100 Hz.
constexpr uint32_t kTruthQueue = 30;

class UpwardCameraNode {
 public:
  UpwardCameraNode(ros::NodeHandle nh, ros::NodeHandle pnh)
      : nh_(nh), pnh_(pnh), tf_listener_(tf_buffer_) {}

  // Throws naming the parameter and its range.
  void init() {
    using endurance_common::Range;
    endurance_common::ParamReader params = endurance_common::privateParams(pnh_);
    const std::string world_file = params.requiredText("world_file", "the lake world YAML");
    std::unique_ptr<LakeWorld> world;
    try {
      world = std::make_unique<LakeWorld>(LakeWorld::load(world_file));
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("~world_file: ") + e.what());
    }
    period_ = 1.0 / params.number("rate", 10.0, 0.5, 120.0, "Hz");

    CameraSpec cam;
    const std::string calibration = params.text("calibration_file", "");
    if (!calibration.empty()) {
      loadCalibration(calibration, &cam);
    }
    cam.width = static_cast<int>(params.integer("width", cam.width, 16, 8192));
    cam.height = static_cast<int>(params.integer("height", cam.height, 16, 8192));
    cam.fx = params.number("fx", cam.fx, 1.0, 1e5, "px");
    cam.fy = params.number("fy", cam.fy, 1.0, 1e5, "px");
    cam.cx = params.number("cx", cam.cx, -1e4, 1e4, "px");
    cam.cy = params.number("cy", cam.cy, -1e4, 1e4, "px");
    cam.exposure = params.number("exposure", cam.exposure, 1e-5, 0.5, "s");
    cam.read_noise = params.number("read_noise", cam.read_noise, 0.0, 50.0, "grey");
    cam.shot_noise = params.number("shot_noise", cam.shot_noise, 0.0, 10.0, "grey/grey");

    SceneSpec scene;
    scene.hole_x = world->holeCentre().x();
    scene.hole_y = world->holeCentre().y();
    scene.hole_radius = world->holeRadius();
    scene.ice_depth = world->iceDraftAt(scene.hole_x, scene.hole_y);
    scene.light_depth = params.number("light/depth", scene.light_depth, -10.0,
                                      scene.ice_depth - 0.1, "m (positive down)");
    scene.blink_hz = params.number("light/blink_hz", 1.3, 0.05, 20.0, "Hz");
    scene.blink_phase = params.number("light/blink_phase", 0.37, 0.0, 1.0, "cycles");
    scene.blink_duty = params.number("light/blink_duty", scene.blink_duty, 0.05, 0.95);
    scene.sun_spots = static_cast<int>(params.integer("sun_spots", scene.sun_spots, 0, 100));
    scene.reflections = static_cast<int>(params.integer("reflections", scene.reflections, 0, 100));
    scene.seed = static_cast<unsigned>(params.integer("seed", 1, 0, 1 << 30));
    renderer_ = std::make_unique<UpwardCameraRenderer>(cam, scene);  // validates the rest

    camera_frame_ = params.frame("camera_frame", camera_frame_);
    base_frame_ = params.frame("base_frame", base_frame_);
    if (params.has("camera_offset")) {
      const std::vector<double> o =
          params.numbers("camera_offset", {}, 3, Range::closed(-10.0, 10.0), "m (base_link)");
      offset_ = Eigen::Vector3d(o[0], o[1], o[2]);
    }
    const double tf_wait = params.number("tf_timeout", 3.0, 0.0, 60.0, "s");
    try {
      const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(
          base_frame_, camera_frame_, ros::Time(0), ros::Duration(tf_wait));
      offset_ = Eigen::Vector3d(t.transform.translation.x, t.transform.translation.y,
                                t.transform.translation.z);
      ROS_INFO("upward_camera: mount (%.3f, %.3f, %.3f) m from tf %s -> %s", offset_.x(),
               offset_.y(), offset_.z(), base_frame_.c_str(), camera_frame_.c_str());
    } catch (const tf2::TransformException& e) {
      ROS_WARN("upward_camera: no tf %s -> %s (%s): using ~camera_offset (%.3f, %.3f, %.3f) m",
               base_frame_.c_str(), camera_frame_.c_str(), e.what(), offset_.x(), offset_.y(),
               offset_.z());
    }

    const std::string labels = params.text("labels_file", "");
    if (!labels.empty()) {
      labels_ = std::fopen(labels.c_str(), "w");
      if (labels_ == nullptr) {
        throw std::invalid_argument("~labels_file '" + labels + "' cannot be written");
      }
      std::fprintf(labels_, "stamp,u,v,lit\n");
    }

    info_.width = static_cast<uint32_t>(cam.width);
    info_.height = static_cast<uint32_t>(cam.height);
    info_.distortion_model = "plumb_bob";
    info_.D.assign(5, 0.0);
    info_.K = {cam.fx, 0.0, cam.cx, 0.0, cam.fy, cam.cy, 0.0, 0.0, 1.0};
    info_.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    info_.P = {cam.fx, 0.0, cam.cx, 0.0, 0.0, cam.fy, cam.cy, 0.0, 0.0, 0.0, 1.0, 0.0};

    image_pub_ = nh_.advertise<sensor_msgs::Image>("camera_up/image_raw", 2);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("camera_up/camera_info", 2);
    odom_sub_ = nh_.subscribe("sim/ground_truth", kTruthQueue, &UpwardCameraNode::onOdom, this,
                              ros::TransportHints().tcpNoDelay());
    ROS_INFO(
        "upward_camera: %dx%d at %.1f Hz (sim time), hole (%.2f, %.2f) r %.2f m, ice %.2f m, "
        "light at %.2f m blinking %.2f Hz",
        cam.width, cam.height, 1.0 / period_, scene.hole_x, scene.hole_y, scene.hole_radius,
        scene.ice_depth, scene.light_depth, scene.blink_hz);
    endurance_common::warnUnread(params, "upward_camera");
  }

  ~UpwardCameraNode() {
    if (labels_ != nullptr) {
      std::fclose(labels_);
    }
  }

 private:
  void onOdom(const nav_msgs::Odometry::ConstPtr& m) {
    const double t = m->header.stamp.toSec();
    if (next_ < 0.0) {
      next_ = t;
    }
    if (t + 1e-9 < next_) {
      return;
    }
    const double late = std::floor((t - next_) / period_);  // whole frame periods missed
    if (late >= 1.0) {
      skipped_ += static_cast<uint64_t>(late);
      ROS_WARN_THROTTLE(10.0, "upward_camera: %lu frame(s) skipped so far (renderer behind)",
                        static_cast<unsigned long>(skipped_));
    }
    next_ += (late + 1.0) * period_;

    const auto& p = m->pose.pose;
    const Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
    if (!q.coeffs().allFinite() || q.norm() < 1e-6) {
      return;
    }
    const auto& v = m->twist.twist.linear;
    const CameraPose pose =
        camera::cameraPoseOfVehicle(Eigen::Vector3d(p.position.x, p.position.y, p.position.z), q,
                                    Eigen::Vector3d(v.x, v.y, v.z), offset_);
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.depth)) {
      return;
    }
    renderer_->render(pose, t, &frame_);

    sensor_msgs::Image img;
    img.header.stamp = m->header.stamp;
    img.header.frame_id = camera_frame_;
    img.height = static_cast<uint32_t>(frame_.image.rows);
    img.width = static_cast<uint32_t>(frame_.image.cols);
    img.encoding = sensor_msgs::image_encodings::MONO8;
    img.step = img.width;
    img.data.assign(frame_.image.datastart, frame_.image.dataend);
    info_.header = img.header;
    info_pub_.publish(info_);
    image_pub_.publish(img);
    if (labels_ != nullptr) {
      if (frame_.in_view) {
        std::fprintf(labels_, "%u.%09u,%.3f,%.3f,%d\n", img.header.stamp.sec,
                     img.header.stamp.nsec, frame_.u, frame_.v, frame_.lit ? 1 : 0);
      } else {
        std::fprintf(labels_, "%u.%09u,,,\n", img.header.stamp.sec, img.header.stamp.nsec);
      }
      std::fflush(labels_);
    }
  }

  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::unique_ptr<UpwardCameraRenderer> renderer_;
  ros::Publisher image_pub_, info_pub_;
  ros::Subscriber odom_sub_;
  sensor_msgs::CameraInfo info_;
  Frame frame_;
  std::string camera_frame_ = "camera_up_optical_frame";
  std::string base_frame_ = "base_link";
  Eigen::Vector3d offset_ = Eigen::Vector3d(0.0, 0.0, 0.85);  // [m] camera in base_link
  double period_ = 0.1;                                       // [s] sim time
  double next_ = -1.0;                                        // [s] sim time of the next frame
  uint64_t skipped_ = 0;
  FILE* labels_ = nullptr;
};

}  // namespace
}  // namespace endurance_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "upward_camera");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  endurance_sim::UpwardCameraNode node(nh, pnh);
  try {
    node.init();
  } catch (const std::exception& e) {
    try {
      endurance_common::failStartup(ros::this_node::getName(), "simulated upward camera", e);
    } catch (const std::exception&) {
      return 1;  // logged and on /diagnostics
    }
  }
  ros::spin();
  return 0;
}
