// Node-level test: the light detector nodelet finds the blinking light in synthetic images and
// reports it where it was drawn; the Dock action server rejects goals it cannot run, with a
// reason, and leaves a hover setpoint.

#include <gtest/gtest.h>

#include <actionlib/client/simple_action_client.h>
#include <cv_bridge/cv_bridge.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/IntParameter.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <endurance_msgs/DockAction.h>
#include <endurance_msgs/LightTarget.h>
#include <endurance_msgs/VelocitySetpoint.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <functional>
#include <map>
#include <mutex>

#include "synthetic_scene.h"

namespace {

struct Truth {
  bool lamp_on;
  double u, v;
};

// Publishes blank frames until the detector answers one (both image and camera_info
// connections are up); returns false after 10 s.
bool warmUp(image_transport::CameraPublisher* pub, ros::Time stamp,
            const std::function<bool()>& answered) {
  sensor_msgs::CameraInfo info;
  info.width = 640;
  info.height = 480;
  info.K = {500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0};
  cv_bridge::CvImage img;
  img.encoding = sensor_msgs::image_encodings::MONO8;
  img.image = cv::Mat(480, 640, CV_8UC1, cv::Scalar(50));
  for (int i = 0; i < 100; ++i) {
    img.header.stamp = stamp + ros::Duration(0.01 * i);
    info.header = img.header;
    pub->publish(*img.toImageMsg(), info);
    ros::Duration(0.1).sleep();
    if (answered()) {
      return true;
    }
  }
  return false;
}

}  // namespace

TEST(DockNodes, DetectorFindsTheBlinkingLight) {
  ros::NodeHandle nh;
  image_transport::ImageTransport it(nh);
  image_transport::CameraPublisher pub = it.advertiseCamera("camera_up/image_raw", 5);
  std::mutex mutex;
  std::map<uint64_t, endurance_msgs::LightTarget> targets;
  ros::Subscriber sub = nh.subscribe<endurance_msgs::LightTarget>(
      "light_target", 100, [&](const endurance_msgs::LightTarget::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        targets[m->header.stamp.toNSec()] = *m;
      });
  for (int i = 0; i < 100 && (pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0); ++i) {
    ros::Duration(0.1).sleep();
  }
  ASSERT_GT(pub.getNumSubscribers(), 0U);
  ASSERT_TRUE(warmUp(&pub, ros::Time(1000, 0), [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return !targets.empty();
  }));
  {
    std::lock_guard<std::mutex> lock(mutex);
    targets.clear();
  }
  endurance_dock::synthetic::SceneParams sp;
  sp.blink_hz = 1.2;
  endurance_dock::synthetic::Scene scene(sp);
  sensor_msgs::CameraInfo info;
  info.width = 640;
  info.height = 480;
  info.K = {500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0};
  info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  info.distortion_model = "plumb_bob";
  std::map<uint64_t, Truth> truth;
  const ros::Time t0(2000, 0);
  const int n = 48;  // 8 s at 6 Hz of image time, sent faster than real time
  for (int i = 0; i < n; ++i) {
    const double t = i / 6.0;
    const auto f = scene.render(t);
    cv_bridge::CvImage img;
    img.header.stamp = t0 + ros::Duration(t);
    img.header.frame_id = "camera_up_optical_frame";
    img.encoding = sensor_msgs::image_encodings::MONO8;
    img.image = f.image;
    info.header = img.header;
    truth[img.header.stamp.toNSec()] = Truth{f.lamp_on, f.u, f.v};
    pub.publish(*img.toImageMsg(), info);
    ros::Duration(0.03).sleep();
  }
  for (int i = 0; i < 50; ++i) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (targets.size() == truth.size()) break;
    }
    ros::Duration(0.1).sleep();
  }
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(targets.size(), truth.size());
  int found_lit = 0;
  for (const auto& kv : targets) {
    const Truth& tr = truth.at(kv.first);
    const auto& m = kv.second;
    EXPECT_EQ(m.threshold, 4);
    EXPECT_GT(m.num_candidates, 0U);
    if (m.found && tr.lamp_on) {
      ++found_lit;
      EXPECT_LT(std::hypot(m.u - tr.u, m.v - tr.v), 2.0);
      EXPECT_NEAR(m.theta_x, std::atan((m.u - 319.5) / 500.0), 1e-6);
      EXPECT_GE(m.score, 4);
    }
  }
  EXPECT_GT(found_lit, 10);
}

TEST(DockNodes, DockServerRejectsWithoutNavigationAndHovers) {
  ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<endurance_msgs::VelocitySetpoint> setpoints;
  ros::Subscriber sub = nh.subscribe<endurance_msgs::VelocitySetpoint>(
      "cmd/velocity", 10, [&](const endurance_msgs::VelocitySetpoint::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        setpoints.push_back(*m);
      });
  actionlib::SimpleActionClient<endurance_msgs::DockAction> client("dock", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(20.0)));
  for (int i = 0; i < 50 && sub.getNumPublishers() == 0; ++i) {
    ros::Duration(0.1).sleep();
  }
  endurance_msgs::DockGoal goal;
  goal.mode = endurance_msgs::DockGoal::MODE_ASCEND;
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  const auto result = client.getResult();
  EXPECT_EQ(result->outcome, endurance_msgs::DockResult::OUTCOME_REJECTED);
  EXPECT_NE(result->message.find("nav/odom"), std::string::npos) << result->message;
  ros::Duration(0.3).sleep();
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_FALSE(setpoints.empty());
  EXPECT_EQ(setpoints.back().surge, 0.0);
  EXPECT_EQ(setpoints.back().sway, 0.0);
  EXPECT_EQ(setpoints.back().depth_mode, endurance_msgs::VelocitySetpoint::DEPTH_MODE_HOLD);
}

TEST(DockNodes, DetectorThresholdUnderDynamicReconfigure) {
  ros::NodeHandle nh;
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::IntParameter p;
  p.name = "score_threshold";
  p.value = 6;
  srv.request.config.ints.push_back(p);
  ASSERT_TRUE(ros::service::waitForService("light_detector/set_parameters", ros::Duration(10.0)));
  ASSERT_TRUE(ros::service::call("light_detector/set_parameters", srv));
  bool applied = false;
  for (const auto& q : srv.response.config.ints) {
    applied = applied || (q.name == "score_threshold" && q.value == 6);
  }
  EXPECT_TRUE(applied);
  image_transport::ImageTransport it(nh);
  image_transport::CameraPublisher pub = it.advertiseCamera("camera_up/image_raw", 5);
  std::mutex mutex;
  std::vector<int> thresholds;
  ros::Subscriber sub = nh.subscribe<endurance_msgs::LightTarget>(
      "light_target", 10, [&](const endurance_msgs::LightTarget::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        thresholds.push_back(m->threshold);
      });
  for (int i = 0; i < 100 && (pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0); ++i) {
    ros::Duration(0.1).sleep();
  }
  ASSERT_TRUE(warmUp(&pub, ros::Time(3000, 0), [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return !thresholds.empty();
  }));
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_FALSE(thresholds.empty());
  EXPECT_EQ(thresholds.back(), 6);
}

TEST(DockNodes, DetectorPublishesDiagnostics) {
  ros::NodeHandle nh;
  std::mutex mutex;
  long images = -1;
  ros::Subscriber sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& st : m->status) {
          if (st.name.find("tracker") == std::string::npos) continue;
          for (const auto& kv : st.values) {
            if (kv.key == "images") {
              std::lock_guard<std::mutex> lock(mutex);
              images = std::stol(kv.value);
            }
          }
        }
      });
  for (int i = 0; i < 50; ++i) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (images >= 0) break;
    }
    ros::Duration(0.1).sleep();
  }
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_GE(images, 48);  // at least the frames of the first test
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_dock_nodes");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
