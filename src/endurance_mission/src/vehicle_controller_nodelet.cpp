// Thin nodelet around VehicleController: velocity setpoints in, thruster forces out.
#include <endurance_msgs/ThrusterCommand.h>
#include <endurance_msgs/VelocitySetpoint.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <exception>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <string>

#include "endurance_common/ros_params.h"
#include "endurance_mission/vehicle_config.h"
#include "endurance_mission/vehicle_controller.h"

namespace endurance_mission {

class VehicleControllerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      start();
    } catch (const std::exception& e) {
      endurance_common::failStartup(getName(), "vehicle controller", e);
    }
  }

  // Reads and checks the parameters, loads the vehicle model, wires the topics. Throws on an
  // invalid parameter or vehicle file (the message names the field and its range).
  void start() {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    using endurance_common::Range;
    endurance_common::ParamReader params = endurance_common::privateParams(pnh);
    const std::string vehicle_file =
        params.requiredText("vehicle_file", "a path to config/vehicle.yaml");
    const double rate = params.number("rate", 20.0, 1.0, 200.0, "Hz");
    timeout_ = params.number("setpoint_timeout", 1.0, 0.05, 60.0, "s");
    odom_timeout_ = params.number("odom_timeout", 0.5, 0.01, 10.0, "s");
    ControllerConfig cfg;
    cfg.max_speed = params.number("max_speed", cfg.max_speed, Range::aboveTo(0.0, 2.0), "m/s");
    cfg.max_heave = params.number("max_heave", cfg.max_heave, Range::aboveTo(0.0, 1.0), "m/s");
    cfg.max_yaw_rate =
        params.number("max_yaw_rate", cfg.max_yaw_rate, Range::aboveTo(0.0, 1.0), "rad/s");
    const VehicleModel model = loadVehicleModel(vehicle_file);
    cfg.net_buoyancy = model.net_buoyancy;
    cfg.quadratic_drag = model.quadratic_drag;
    cfg.linear_drag = model.linear_drag;
    controller_ = std::make_unique<VehicleController>(
        cfg, ThrustAllocator(model.thrusters, model.max_thrust));
    n_thrusters_ = model.thrusters.size();
    dt_ = 1.0 / rate;

    pub_ = nh.advertise<endurance_msgs::ThrusterCommand>("thrusters/command", 10);
    sub_odom_ = nh.subscribe("odom", 10, &VehicleControllerNodelet::odomCb, this,
                             ros::TransportHints().tcpNoDelay());
    sub_sp_ = nh.subscribe("cmd/velocity", 10, &VehicleControllerNodelet::setpointCb, this);
    timer_ = nh.createTimer(ros::Duration(dt_), &VehicleControllerNodelet::step, this);
    endurance_common::warnUnread(params, getName());
  }

  void odomCb(const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& p = m->pose.pose;
    state_.position = {p.position.x, p.position.y, p.position.z};
    state_.orientation =
        Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
            .normalized();
    const auto& t = m->twist.twist;
    state_.linear_velocity = {t.linear.x, t.linear.y, t.linear.z};
    state_.angular_velocity = {t.angular.x, t.angular.y, t.angular.z};
    last_odom_ = ros::Time::now();
    if (!state_.position.allFinite() || !state_.orientation.coeffs().allFinite()) {
      NODELET_WARN_THROTTLE(5.0, "odometry with non-finite values ignored");
      last_odom_ = ros::Time();
    }
  }

  void setpointCb(const endurance_msgs::VelocitySetpoint::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    Setpoint sp;
    sp.surge = m->surge;
    sp.sway = m->sway;
    sp.heave = m->heave;
    sp.yaw_rate = m->yaw_rate;
    sp.depth = m->depth;
    sp.heading = m->heading;
    switch (m->depth_mode) {
      case endurance_msgs::VelocitySetpoint::DEPTH_MODE_VELOCITY:
        sp.depth_mode = Setpoint::DepthMode::kVelocity;
        break;
      case endurance_msgs::VelocitySetpoint::DEPTH_MODE_HOLD:
        sp.depth_mode = Setpoint::DepthMode::kHold;
        break;
      case endurance_msgs::VelocitySetpoint::DEPTH_MODE_IDLE:
        sp.depth_mode = Setpoint::DepthMode::kIdle;
        break;
      default:
        NODELET_ERROR_THROTTLE(5.0, "setpoint rejected: depth_mode %u not in {0,1,2}",
                               m->depth_mode);
        return;
    }
    if (m->heading_mode > endurance_msgs::VelocitySetpoint::HEADING_MODE_HOLD) {
      NODELET_ERROR_THROTTLE(5.0, "setpoint rejected: heading_mode %u not in {0,1}",
                             m->heading_mode);
      return;
    }
    sp.heading_mode = m->heading_mode == endurance_msgs::VelocitySetpoint::HEADING_MODE_HOLD
                          ? Setpoint::HeadingMode::kHold
                          : Setpoint::HeadingMode::kRate;
    for (double v : {sp.surge, sp.sway, sp.heave, sp.yaw_rate, sp.depth, sp.heading}) {
      if (!std::isfinite(v)) {
        NODELET_ERROR_THROTTLE(5.0, "setpoint rejected: non-finite field");
        return;
      }
    }
    if (sp.depth_mode == Setpoint::DepthMode::kHold && (sp.depth < 0.0 || sp.depth > 100.0)) {
      NODELET_ERROR_THROTTLE(5.0, "setpoint rejected: depth %.2f m outside 0..100 m", sp.depth);
      return;
    }
    setpoint_ = sp;
    last_setpoint_ = ros::Time::now();
  }

  void step(const ros::TimerEvent&) {
    endurance_msgs::ThrusterCommand cmd;
    cmd.header.stamp = ros::Time::now();
    cmd.thrust.assign(n_thrusters_, 0.0);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const ros::Time now = ros::Time::now();
      const bool odom_ok = !last_odom_.isZero() && (now - last_odom_).toSec() < odom_timeout_;
      const bool sp_ok = !last_setpoint_.isZero() && (now - last_setpoint_).toSec() < timeout_;
      if (odom_ok && sp_ok) {
        const Eigen::VectorXd u = controller_->update(setpoint_, state_, dt_);
        for (std::size_t i = 0; i < n_thrusters_; ++i)
          cmd.thrust[i] = u[static_cast<Eigen::Index>(i)];
      } else {
        // No fresh setpoint or odometry: thrusters idle; the positive buoyancy takes the vehicle
        // up against the ice, the safe state under an ice cover.
        controller_->reset();
      }
    }
    pub_.publish(cmd);
  }

  std::unique_ptr<VehicleController> controller_;
  std::size_t n_thrusters_ = 0;
  double dt_ = 0.05, timeout_ = 1.0, odom_timeout_ = 0.5;
  std::mutex mutex_;
  VehicleState state_;
  Setpoint setpoint_;
  ros::Time last_odom_, last_setpoint_;
  ros::Publisher pub_;
  ros::Subscriber sub_odom_, sub_sp_;
  ros::Timer timer_;
};

}  // namespace endurance_mission

PLUGINLIB_EXPORT_CLASS(endurance_mission::VehicleControllerNodelet, nodelet::Nodelet)
