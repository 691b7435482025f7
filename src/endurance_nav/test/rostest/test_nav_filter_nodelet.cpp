#include "endurance_nav/nav_filter.h"
#include "endurance_nav/ros_interface.h"
#include "endurance_nav/synthetic_bag.h"
#include "endurance_nav/synthetic_mission.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdio>
#include <mutex>
#include <set>
#include <string>

namespace endurance_nav {
namespace {

constexpr double kPace = 40.0;      // mission seconds per wall second
constexpr double kOffset = 1000.0;  // [s] header stamps = mission time + offset

TEST(NavFilterNodelet, AidedMissionThroughTopics) {
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  ros::Publisher imu_pub = nh.advertise<sensor_msgs::Imu>("imu/data", 1000);
  ros::Publisher dvl_pub = nh.advertise<endurance_msgs::Dvl>("dvl/data", 100);
  ros::Publisher fwd_pub = nh.advertise<sensor_msgs::FluidPressure>("depth/fwd/pressure", 100);
  ros::Publisher aft_pub = nh.advertise<sensor_msgs::FluidPressure>("depth/aft/pressure", 100);
  ros::Publisher usbl_pub = nh.advertise<endurance_msgs::UsblFix>("usbl/fix", 100);

  std::mutex mutex;
  nav_msgs::Odometry last_odom;
  std::set<int> modes;
  int odom_count = 0, accepted = 0, diagnostics = 0;
  ros::Subscriber odom_sub =
      nh.subscribe<nav_msgs::Odometry>("nav/odom", 1000, [&](const nav_msgs::OdometryConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        last_odom = *m;
        ++odom_count;
      });
  ros::Subscriber status_sub = nh.subscribe<endurance_msgs::NavStatus>(
      "nav/status", 100, [&](const endurance_msgs::NavStatusConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        modes.insert(m->mode);
      });
  ros::Subscriber accepted_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "nav/usbl_accepted", 100, [&](const geometry_msgs::PoseWithCovarianceStampedConstPtr&) {
        std::lock_guard<std::mutex> lock(mutex);
        ++accepted;
      });
  ros::Subscriber diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArrayConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& s : m->status) {
          if (s.name.find("filter") != std::string::npos) ++diagnostics;
        }
      });
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer);
  ros::AsyncSpinner spinner(2);
  spinner.start();

  // Wait for the nodelet's subscriptions.
  const ros::WallTime wait_until = ros::WallTime::now() + ros::WallDuration(20.0);
  while (imu_pub.getNumSubscribers() == 0 && ros::WallTime::now() < wait_until) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GT(imu_pub.getNumSubscribers(), 0u);
  ros::WallDuration(0.5).sleep();

  SyntheticConfig sc;
  sc.waypoints = {{0.0, 0.0}, {120.0, 0.0}, {120.0, 30.0}, {0.0, 0.0}};
  sc.seed = 5;
  sc.dvl_dropouts = {{150.0, 210.0}};  // 60 s without DVL lock mid-transit
  const Mounting mounting = defaultMounting();
  applyMounting(mounting, &sc);
  SyntheticMission mission(sc);
  const Eigen::Quaterniond q_base_imu(mounting.imu.rotation());
  const ros::WallTime start = ros::WallTime::now();
  SyntheticEvent e;
  while (mission.next(&e) && ros::ok()) {
    const ros::WallTime due = start + ros::WallDuration(e.delivery / kPace);
    const ros::WallDuration rest = due - ros::WallTime::now();  // computed once: never negative
    if (rest.toSec() > 0.0) rest.sleep();
    switch (e.type) {
      case SyntheticEvent::Type::kImu: {
        sensor_msgs::Imu m;
        m.header.stamp = ros::Time(kOffset + e.imu.stamp);
        m.header.frame_id = "imu_link";
        const Eigen::Quaterniond q = e.imu.orientation * q_base_imu;
        m.orientation.w = q.w();
        m.orientation.x = q.x();
        m.orientation.y = q.y();
        m.orientation.z = q.z();
        m.angular_velocity.x = e.imu.angular_velocity.x();
        m.angular_velocity.y = e.imu.angular_velocity.y();
        m.angular_velocity.z = e.imu.angular_velocity.z();
        m.linear_acceleration.x = e.imu.linear_acceleration.x();
        m.linear_acceleration.y = e.imu.linear_acceleration.y();
        m.linear_acceleration.z = e.imu.linear_acceleration.z();
        imu_pub.publish(m);
        break;
      }
      case SyntheticEvent::Type::kDvl: {
        endurance_msgs::Dvl m;
        m.header.stamp = ros::Time(kOffset + e.dvl.stamp);
        m.header.frame_id = "dvl_link";
        m.velocity_mode = endurance_msgs::Dvl::VELOCITY_MODE_BOTTOM;
        m.bottom_lock = e.dvl.velocity_valid;
        m.velocity.x = e.dvl.velocity.x();
        m.velocity.y = e.dvl.velocity.y();
        m.velocity.z = e.dvl.velocity.z();
        m.altitude = 20.0;
        for (std::size_t i = 0; i < 4; ++i) m.beam_valid[i] = e.dvl.beam_valid[i];
        dvl_pub.publish(m);
        break;
      }
      case SyntheticEvent::Type::kPressure: {
        sensor_msgs::FluidPressure m;
        m.header.stamp = ros::Time(kOffset + e.pressure.stamp);
        m.fluid_pressure = e.pressure.pressure;
        (e.pressure.sensor == 0 ? fwd_pub : aft_pub).publish(m);
        break;
      }
      case SyntheticEvent::Type::kUsbl: {
        endurance_msgs::UsblFix m;
        m.header.stamp = ros::Time(kOffset + e.usbl.stamp);
        m.header.frame_id = "usbl_link";
        m.status = endurance_msgs::UsblFix::STATUS_OK;
        m.position.x = e.usbl.relative_position.x();
        m.position.y = e.usbl.relative_position.y();
        m.position.z = e.usbl.relative_position.z();
        m.range = e.usbl.range;
        usbl_pub.publish(m);
        break;
      }
    }
  }
  ros::WallDuration(1.5).sleep();

  std::lock_guard<std::mutex> lock(mutex);
  const TruthSample& truth = mission.truth();
  ASSERT_GT(odom_count, 1000);
  EXPECT_EQ(last_odom.header.frame_id, "map");
  EXPECT_EQ(last_odom.child_frame_id, "base_link");
  EXPECT_NEAR(last_odom.header.stamp.toSec(), kOffset + truth.stamp, 0.1);
  const double err = std::hypot(last_odom.pose.pose.position.x - truth.position.x(),
                                last_odom.pose.pose.position.y - truth.position.y());
  EXPECT_LT(err, 1.0);  // stated tolerance for this 300 m aided mission
  EXPECT_NEAR(last_odom.pose.pose.position.z, truth.position.z(), 0.1);
  EXPECT_GT(last_odom.pose.covariance[0], 0.0);
  EXPECT_GT(accepted, 20);
  EXPECT_TRUE(modes.count(endurance_msgs::NavStatus::MODE_AIDED));
  EXPECT_TRUE(modes.count(endurance_msgs::NavStatus::MODE_INERTIAL_ONLY));
  EXPECT_GT(diagnostics, 0);
  EXPECT_TRUE(tf_buffer.canTransform("map", "odom", ros::Time(0)));
  EXPECT_TRUE(tf_buffer.canTransform("odom", "base_link", ros::Time(0)));
  // The periodic checkpoint is on disk and recent.
  std::string path;
  pnh.param<std::string>("checkpoint_file", path, "/tmp/endurance_nav_rostest.ckpt");
  Checkpoint c;
  std::string error;
  ASSERT_TRUE(readCheckpoint(path, &c, &error)) << error;
  EXPECT_GT(c.stamp, kOffset + truth.stamp - 30.0);
  EXPECT_GT(c.fixes_accepted, 10u);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace endurance_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "nav_filter_nodelet_test");
  return RUN_ALL_TESTS();
}
