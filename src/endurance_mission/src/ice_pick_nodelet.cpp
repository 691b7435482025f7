// The ice-pick manoeuvre's detector as a nodelet: decides from what the vehicle measures (depth and
// its rate and the horizontal speed from the navigation filter's nav/odom, the touch from the
// IMU's imu/data) whether the vehicle floats up, touches the ice, or rests against it, and
// publishes that on mission/ice_pick (endurance_msgs/IcePickState) — the one source of truth the
// executive and the profiler act on. Never reads the simulator's contacts.
//
// Subscribes  nav/odom (nav_msgs/Odometry, map), imu/data (sensor_msgs/Imu, optional),
//             mission/ice_pick/request (std_msgs/Bool: true starts an ice-pick, false ends it).
// Publishes   mission/ice_pick (endurance_msgs/IcePickState) at ~rate and on every change.
// Parameters  ~mode: on_request (the executive starts it) | always (restarts itself whenever idle
//             or failed: a vehicle without the executive, e.g. a cast commanded by hand);
//             ~rate [Hz]; ~odom_timeout [s]; ~contact_depth, ~contact_tolerance [m], ~stop_rate,
//             ~settle_speed, ~leave_rate [m/s], ~contact_time, ~settle_time, ~timeout [s],
//             ~bump_accel [m/s^2] (endurance_mission::IcePickConfig).
#include <endurance_msgs/IcePickState.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Bool.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>

#include "endurance_common/ros_params.h"
#include "endurance_mission/ice_pick.h"

namespace endurance_mission {

class IcePickNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      start();
    } catch (const std::exception& e) {
      endurance_common::failStartup(getName(), "ice-pick detector", e);
    }
  }

  void start() {
    ros::NodeHandle& nh = getNodeHandle();
    using endurance_common::Range;
    endurance_common::ParamReader p = endurance_common::privateParams(getPrivateNodeHandle());
    always_ = p.choice("mode", "on_request", {"on_request", "always"}) == "always";
    const double rate = p.number("rate", 10.0, 0.5, 200.0, "Hz");
    period_ = 1.0 / rate;
    odom_timeout_ = p.number("odom_timeout", 1.0, Range::aboveTo(0.0, 60.0), "s");
    IcePickConfig c;
    c.contact_depth = p.number("contact_depth", c.contact_depth, 0.0, 100.0, "m");
    c.contact_tolerance = p.number("contact_tolerance", c.contact_tolerance, 0.05, 20.0, "m");
    c.min_rise = p.number("min_rise", c.min_rise, 0.0, 20.0, "m");
    c.stop_rate = p.number("stop_rate", c.stop_rate, Range::aboveTo(0.0, 1.0), "m/s");
    c.contact_time = p.number("contact_time", c.contact_time, 0.0, 600.0, "s");
    c.settle_speed = p.number("settle_speed", c.settle_speed, Range::aboveTo(0.0, 1.0), "m/s");
    c.settle_time = p.number("settle_time", c.settle_time, 0.0, 600.0, "s");
    c.leave_rate = p.number("leave_rate", c.leave_rate, Range::aboveTo(0.0, 2.0), "m/s");
    c.bump_accel = p.number("bump_accel", c.bump_accel, Range::aboveTo(0.0, 100.0), "m/s^2");
    c.timeout = p.number("timeout", c.timeout, Range::aboveTo(0.0, 7200.0), "s");
    detector_ = std::make_unique<IcePickDetector>(c);  // validates (leave_rate > stop_rate, ...)
    endurance_common::warnUnread(p, getName());

    pub_ = nh.advertise<endurance_msgs::IcePickState>("mission/ice_pick", 10);
    odom_sub_ = nh.subscribe("nav/odom", 20, &IcePickNodelet::odomCb, this);
    imu_sub_ = nh.subscribe("imu/data", 50, &IcePickNodelet::imuCb, this);
    request_sub_ = nh.subscribe("mission/ice_pick/request", 5, &IcePickNodelet::requestCb, this);
    timer_ = nh.createTimer(ros::Duration(period_), &IcePickNodelet::tick, this);
    NODELET_INFO("ice-pick detector: %s, ice contact expected at %.2f +- %.2f m",
                 always_ ? "always on" : "started on request", c.contact_depth,
                 c.contact_tolerance);
  }

  void requestCb(const std_msgs::Bool::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (always_) return;
    const bool running = detector_->state() != IcePickState::IDLE;
    if (m->data && !running) {
      detector_->start(ros::Time::now().toSec());
      publishLocked(ros::Time::now());
    } else if (!m->data && running) {
      detector_->stop();
      publishLocked(ros::Time::now());
    }
  }

  void imuCb(const sensor_msgs::Imu::ConstPtr& m) {
    const auto& q = m->orientation;
    const auto& a = m->linear_acceleration;
    Eigen::Quaterniond r(q.w, q.x, q.y, q.z);
    if (!std::isfinite(r.norm()) || r.norm() < 0.5) return;
    const Eigen::Vector3d world = r.normalized() * Eigen::Vector3d(a.x, a.y, a.z);
    if (!world.allFinite()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    vertical_accel_ = world.z() - 9.81;  // specific force less gravity: the touch's jolt
    imu_stamp_ = ros::Time::now();
  }

  void odomCb(const nav_msgs::Odometry::ConstPtr& m) {
    const auto& q = m->pose.pose.orientation;
    const auto& v = m->twist.twist.linear;
    Eigen::Quaterniond r(q.w, q.x, q.y, q.z);
    const Eigen::Vector3d vel = r.normalized() * Eigen::Vector3d(v.x, v.y, v.z);  // map
    IcePickInput in;
    const ros::Time now = ros::Time::now();
    in.t = now.toSec();
    in.depth = -m->pose.pose.position.z;
    in.depth_rate = -vel.z();
    in.horizontal_speed = std::hypot(vel.x(), vel.y());
    std::lock_guard<std::mutex> lock(mutex_);
    if (!imu_stamp_.isZero() && (now - imu_stamp_).toSec() < 0.5) {
      in.vertical_accel = vertical_accel_;
    }
    last_odom_ = now;
    depth_ = in.depth;
    if (always_ && (detector_->state() == IcePickState::IDLE ||
                    detector_->state() == IcePickState::FAILED)) {
      detector_->start(in.t);
    }
    const IcePickState before = detector_->state();
    detector_->update(in);
    if (detector_->state() != before) {
      NODELET_INFO("ice-pick: %s -> %s: %s", toString(before), toString(detector_->state()),
                   detector_->reason().c_str());
      publishLocked(now);
    }
  }

  void tick(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    if (detector_->state() != IcePickState::IDLE && !last_odom_.isZero() &&
        (now - last_odom_).toSec() > odom_timeout_) {
      NODELET_WARN_THROTTLE(5.0, "ice-pick: no navigation for %.1f s: state held at %s",
                            (now - last_odom_).toSec(), toString(detector_->state()));
    }
    publishLocked(now);
  }

  void publishLocked(const ros::Time& now) {
    endurance_msgs::IcePickState s;
    s.header.stamp = now;
    s.state = static_cast<uint8_t>(detector_->state());
    s.state_name = toString(detector_->state());
    s.reason = detector_->reason();
    s.time_in_state = detector_->timeInState();
    s.depth = depth_;
    s.bump_seen = detector_->bumpSeen();
    // Without fresh navigation nothing is known about the rest: never report SETTLED then.
    if (detector_->state() == IcePickState::SETTLED &&
        (last_odom_.isZero() || (now - last_odom_).toSec() > odom_timeout_)) {
      s.state = endurance_msgs::IcePickState::CONTACT;
      s.state_name = toString(IcePickState::CONTACT);
      s.reason = "navigation stale: the rest against the ice is not confirmed";
    }
    pub_.publish(s);
  }

  std::unique_ptr<IcePickDetector> detector_;
  bool always_ = false;
  double period_ = 0.1, odom_timeout_ = 1.0;
  double vertical_accel_ = 0.0, depth_ = std::nan("");
  ros::Time imu_stamp_, last_odom_;
  std::mutex mutex_;
  ros::Publisher pub_;
  ros::Subscriber odom_sub_, imu_sub_, request_sub_;
  ros::Timer timer_;
};

}  // namespace endurance_mission

PLUGINLIB_EXPORT_CLASS(endurance_mission::IcePickNodelet, nodelet::Nodelet)
