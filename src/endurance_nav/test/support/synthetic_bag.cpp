#include "endurance_nav/synthetic_bag.h"

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <limits>

namespace endurance_nav {

void applyMounting(const Mounting& m, SyntheticConfig* c) {
  c->dvl.lever_arm = m.dvl.translation();
  c->dvl.mounting = Eigen::Quaterniond(m.dvl.rotation());
  c->usbl.lever_arm = m.usbl.translation();
  c->usbl.mounting = Eigen::Quaterniond(m.usbl.rotation());
  c->usbl.transponder_position = m.transponder;
  c->depth_sensors.lever_arm = {{m.depth_fwd, m.depth_aft}};
}

bool writeSyntheticBag(const SyntheticConfig& config, const Mounting& mounting,
                       const std::string& path, double time_offset, std::size_t* messages,
                       std::string* error) {
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    const RosFrames frames;
    const ros::Time t0(time_offset);
    tf2_msgs::TFMessage statics;
    auto add = [&](const std::string& parent, const std::string& child,
                   const Eigen::Isometry3d& t) {
      geometry_msgs::TransformStamped ts = tf2::eigenToTransform(t);
      ts.header.stamp = t0;
      ts.header.frame_id = parent;
      ts.child_frame_id = child;
      statics.transforms.push_back(ts);
    };
    add(frames.base, frames.imu, mounting.imu);
    add(frames.base, frames.dvl, mounting.dvl);
    add(frames.base, frames.usbl, mounting.usbl);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = mounting.depth_fwd;
    add(frames.base, frames.depth_fwd, t);
    t.translation() = mounting.depth_aft;
    add(frames.base, frames.depth_aft, t);
    t.translation() = mounting.transponder;
    add(frames.map, frames.transponder, t);
    bag.write("/tf_static", t0, statics);

    SyntheticMission mission(config);
    const Eigen::Quaterniond q_base_imu(mounting.imu.rotation());
    SyntheticEvent e;
    std::size_t count = 0;
    double next_truth = 0.0;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    while (mission.next(&e)) {
      const ros::Time when(time_offset + e.delivery);
      switch (e.type) {
        case SyntheticEvent::Type::kImu: {
          sensor_msgs::Imu m;
          m.header.stamp = ros::Time(time_offset + e.imu.stamp);
          m.header.frame_id = frames.imu;
          const Eigen::Quaterniond q = e.imu.orientation * q_base_imu;  // imu_link in map
          m.orientation.w = q.w();
          m.orientation.x = q.x();
          m.orientation.y = q.y();
          m.orientation.z = q.z();
          const Eigen::Vector3d w = q_base_imu.conjugate() * e.imu.angular_velocity;
          const Eigen::Vector3d a = q_base_imu.conjugate() * e.imu.linear_acceleration;
          m.angular_velocity.x = w.x();
          m.angular_velocity.y = w.y();
          m.angular_velocity.z = w.z();
          m.linear_acceleration.x = a.x();
          m.linear_acceleration.y = a.y();
          m.linear_acceleration.z = a.z();
          bag.write("/imu/data", when, m);
          const TruthSample& truth = mission.truth();
          if (truth.stamp >= next_truth) {
            next_truth = truth.stamp + 0.1;
            nav_msgs::Odometry o;
            o.header.stamp = ros::Time(time_offset + truth.stamp);
            o.header.frame_id = frames.map;
            o.child_frame_id = frames.base;
            o.pose.pose.position.x = truth.position.x();
            o.pose.pose.position.y = truth.position.y();
            o.pose.pose.position.z = truth.position.z();
            o.pose.pose.orientation.w = truth.attitude.w();
            o.pose.pose.orientation.x = truth.attitude.x();
            o.pose.pose.orientation.y = truth.attitude.y();
            o.pose.pose.orientation.z = truth.attitude.z();
            bag.write("/sim/ground_truth", when, o);
            ++count;
          }
          break;
        }
        case SyntheticEvent::Type::kDvl: {
          endurance_msgs::Dvl m;
          m.header.stamp = ros::Time(time_offset + e.dvl.stamp);
          m.header.frame_id = frames.dvl;
          m.velocity_mode = endurance_msgs::Dvl::VELOCITY_MODE_BOTTOM;
          m.coordinate_mode = endurance_msgs::Dvl::COORDINATE_INSTRUMENT;
          m.bottom_lock = e.dvl.velocity_valid;
          m.velocity.x = e.dvl.velocity_valid ? e.dvl.velocity.x() : nan;
          m.velocity.y = e.dvl.velocity_valid ? e.dvl.velocity.y() : nan;
          m.velocity.z = e.dvl.velocity_valid ? e.dvl.velocity.z() : nan;
          m.altitude = e.dvl.altitude >= 0.0 ? e.dvl.altitude : nan;
          int good = 0;
          for (std::size_t i = 0; i < 4; ++i) {
            m.beam_valid[i] = e.dvl.beam_valid[i];
            good += e.dvl.beam_valid[i] ? 1 : 0;
          }
          m.num_good_beams = static_cast<std::uint8_t>(good);
          bag.write("/dvl/data", when, m);
          break;
        }
        case SyntheticEvent::Type::kPressure: {
          sensor_msgs::FluidPressure m;
          m.header.stamp = ros::Time(time_offset + e.pressure.stamp);
          m.header.frame_id = e.pressure.sensor == 0 ? frames.depth_fwd : frames.depth_aft;
          m.fluid_pressure = e.pressure.pressure;
          m.variance = 4.0e4;
          bag.write(e.pressure.sensor == 0 ? "/depth/fwd/pressure" : "/depth/aft/pressure", when,
                    m);
          break;
        }
        case SyntheticEvent::Type::kUsbl: {
          endurance_msgs::UsblFix m;
          m.header.stamp = ros::Time(time_offset + e.usbl.stamp);
          m.header.frame_id = frames.usbl;
          m.status = endurance_msgs::UsblFix::STATUS_OK;
          m.transponder_id = "B1";
          m.position.x = e.usbl.relative_position.x();
          m.position.y = e.usbl.relative_position.y();
          m.position.z = e.usbl.relative_position.z();
          m.range = e.usbl.range;
          m.expected_accuracy = nan;
          m.position_covariance[0] = -1.0;
          bag.write("/usbl/fix", when, m);
          break;
        }
      }
      ++count;
    }
    bag.close();
    if (messages != nullptr) *messages = count;
  } catch (const std::exception& ex) {
    *error = "cannot write bag '" + path + "': " + ex.what();
    return false;
  }
  return true;
}

}  // namespace endurance_nav
