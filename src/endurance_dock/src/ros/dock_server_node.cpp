// dock_server: the endurance_msgs/Dock action (modes ASCEND and DESCEND), a thin wrapper over
// DockingStateMachine.
//
// Subscribes  nav/odom (nav_msgs/Odometry, map frame, z up: depth = -z), nav/status
//             (endurance_msgs/NavStatus: distance travelled), light_target
//             (endurance_msgs/LightTarget from the light detector)
// Publishes   cmd/velocity (endurance_msgs/VelocitySetpoint) while a goal runs, and a hover
//             setpoint (zero surge/sway, hold depth) on every exit: success, abort, preempt.
// Parameters  ~hole_x, ~hole_y [m] in map; ~control_rate [Hz]; ~light_timeout, ~odom_timeout
//             [s]; the DockParams fields (see config/dock.yaml).

#include <actionlib/server/simple_action_server.h>
#include <endurance_msgs/DockAction.h>
#include <endurance_msgs/LightTarget.h>
#include <endurance_msgs/NavStatus.h>
#include <endurance_msgs/VelocitySetpoint.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "endurance_dock/docking_state_machine.h"

namespace endurance_dock {

class DockServer {
 public:
  DockServer(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
      : nh_(nh),
        server_(
            nh, name, [this](const endurance_msgs::DockGoalConstPtr& g) { execute(g); }, false) {
    DockParams p;
    pnh.param("ice_depth", p.ice_depth, p.ice_depth);
    pnh.param("light_depth", p.light_depth, p.light_depth);
    pnh.param("surface_depth", p.surface_depth, p.surface_depth);
    pnh.param("descend_depth", p.descend_depth, p.descend_depth);
    pnh.param("search_speed", p.search_speed, p.search_speed);
    pnh.param("waypoint_tolerance", p.waypoint_tolerance, p.waypoint_tolerance);
    pnh.param("lost_timeout", p.lost_timeout, p.lost_timeout);
    pnh.param("spiral/camera_fov", p.spiral.camera_fov, p.spiral.camera_fov);
    pnh.param("spiral/overlap", p.spiral.overlap, p.spiral.overlap);
    pnh.param("spiral/min_arm_spacing", p.spiral.min_arm_spacing, p.spiral.min_arm_spacing);
    pnh.param("spiral/max_arm_spacing", p.spiral.max_arm_spacing, p.spiral.max_arm_spacing);
    pnh.param("spiral/drift_fraction", p.spiral.drift_fraction, p.spiral.drift_fraction);
    pnh.param("spiral/drift_sigmas", p.spiral.drift_sigmas, p.spiral.drift_sigmas);
    pnh.param("spiral/min_radius", p.spiral.min_radius, p.spiral.min_radius);
    pnh.param("spiral/max_radius", p.spiral.max_radius, p.spiral.max_radius);
    pnh.param("spiral/restart_growth", p.spiral.restart_growth, p.spiral.restart_growth);
    pnh.param("spiral/max_spirals", p.spiral.max_spirals, p.spiral.max_spirals);
    pnh.param("spiral/waypoint_spacing", p.spiral.waypoint_spacing, p.spiral.waypoint_spacing);
    pnh.param("lateral/kp", p.lateral.kp, p.lateral.kp);
    pnh.param("lateral/kd", p.lateral.kd, p.lateral.kd);
    pnh.param("lateral/max_speed", p.lateral.max_speed, p.lateral.max_speed);
    pnh.param("lateral/mount_yaw", p.lateral.mount_yaw, p.lateral.mount_yaw);
    pnh.param("vertical/kp", p.vertical.kp, p.vertical.kp);
    pnh.param("vertical/ki", p.vertical.ki, p.vertical.ki);
    pnh.param("vertical/kd", p.vertical.kd, p.vertical.kd);
    pnh.param("vertical/max_speed", p.vertical.max_speed, p.vertical.max_speed);
    pnh.param("vertical/centre_gate", p.vertical.centre_gate, p.vertical.centre_gate);
    pnh.param("hole_x", hole_.x(), 0.0);
    pnh.param("hole_y", hole_.y(), 0.0);
    pnh.param("control_rate", rate_, 10.0);
    pnh.param("light_timeout", light_timeout_, 1.0);
    pnh.param("odom_timeout", odom_timeout_, 1.0);
    if (!(rate_ >= 1.0 && rate_ <= 100.0)) {
      throw std::invalid_argument("~control_rate = " + std::to_string(rate_) +
                                  " Hz is outside [1, 100]");
    }
    if (!(light_timeout_ > 0.0 && light_timeout_ <= 10.0)) {
      throw std::invalid_argument("~light_timeout must be in (0, 10] s");
    }
    if (!(odom_timeout_ > 0.0 && odom_timeout_ <= 10.0)) {
      throw std::invalid_argument("~odom_timeout must be in (0, 10] s");
    }
    if (!hole_.allFinite()) {
      throw std::invalid_argument("~hole_x, ~hole_y must be finite");
    }
    sm_ = std::make_unique<DockingStateMachine>(p);  // throws naming the bad field
    cmd_pub_ = nh_.advertise<endurance_msgs::VelocitySetpoint>("cmd/velocity", 10);
    odom_sub_ = nh_.subscribe("nav/odom", 20, &DockServer::odomCb, this);
    status_sub_ = nh_.subscribe("nav/status", 5, &DockServer::statusCb, this);
    light_sub_ = nh_.subscribe("light_target", 20, &DockServer::lightCb, this);
    server_.start();  // last: everything it uses exists
  }

 private:
  void odomCb(const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& q = m->pose.pose.orientation;
    in_.position = Eigen::Vector2d(m->pose.pose.position.x, m->pose.pose.position.y);
    in_.depth = -m->pose.pose.position.z;
    in_.yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    odom_time_ = ros::Time::now();
    have_odom_ = true;
  }
  void statusCb(const endurance_msgs::NavStatus::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    distance_travelled_ = m->distance_travelled;
  }
  void lightCb(const endurance_msgs::LightTarget::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    light_ = *m;
    light_time_ = ros::Time::now();
  }

  void publish(const DockCommand& c) {
    endurance_msgs::VelocitySetpoint sp;
    sp.header.stamp = ros::Time::now();
    sp.header.frame_id = "base_link";
    sp.surge = c.surge;
    sp.sway = c.sway;
    sp.heading_mode = endurance_msgs::VelocitySetpoint::HEADING_MODE_RATE;
    sp.yaw_rate = 0.0;
    switch (c.vertical) {
      case DockCommand::Vertical::kVelocity:
        sp.depth_mode = endurance_msgs::VelocitySetpoint::DEPTH_MODE_VELOCITY;
        sp.heave = c.heave;
        break;
      case DockCommand::Vertical::kHold:
        sp.depth_mode = endurance_msgs::VelocitySetpoint::DEPTH_MODE_HOLD;
        sp.depth = c.hold_depth;
        break;
      case DockCommand::Vertical::kIdle:
        sp.depth_mode = endurance_msgs::VelocitySetpoint::DEPTH_MODE_IDLE;
        break;
    }
    cmd_pub_.publish(sp);
  }

  DockInput snapshot(bool* odom_fresh) {
    std::lock_guard<std::mutex> lock(mutex_);
    DockInput in = in_;
    const ros::Time now = ros::Time::now();
    in.stamp = now.toSec();
    *odom_fresh = have_odom_ && (now - odom_time_).toSec() <= odom_timeout_;
    const bool light_fresh = (now - light_time_).toSec() <= light_timeout_;
    in.light_found = light_fresh && light_.found && std::isfinite(light_.theta_x) &&
                     std::isfinite(light_.theta_y);
    in.theta_x = in.light_found ? light_.theta_x : 0.0;
    in.theta_y = in.light_found ? light_.theta_y : 0.0;
    return in;
  }

  void execute(const endurance_msgs::DockGoalConstPtr& goal) {
    endurance_msgs::DockResult result;
    const ros::Time start = ros::Time::now();
    bool odom_fresh = false;
    DockInput in = snapshot(&odom_fresh);
    auto finish = [&](uint8_t outcome, const std::string& message) {
      publish(sm_->preempt(in));  // hover, thrusters in a safe state, whatever the exit
      result.outcome = outcome;
      result.message = message;
      result.spirals_flown = static_cast<uint32_t>(sm_->spiralsFlown());
      result.duration = (ros::Time::now() - start).toSec();
      result.lateral_sigma = sm_->lateralSigma();
    };
    if (!odom_fresh) {
      finish(endurance_msgs::DockResult::OUTCOME_REJECTED, "no fresh nav/odom: cannot dock");
      server_.setAborted(result, result.message);
      return;
    }
    DockGoal g;
    g.mode = goal->mode == endurance_msgs::DockGoal::MODE_DESCEND ? DockMode::kDescend
                                                                  : DockMode::kAscend;
    if (goal->mode > endurance_msgs::DockGoal::MODE_DESCEND) {
      finish(
          endurance_msgs::DockResult::OUTCOME_REJECTED,
          "mode = " + std::to_string(goal->mode) + " is not MODE_ASCEND (0) or MODE_DESCEND (1)");
      server_.setAborted(result, result.message);
      return;
    }
    g.hole = hole_;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      g.distance_travelled = distance_travelled_;
    }
    g.search_radius_max = goal->search_radius_max;
    g.max_spirals = static_cast<int>(std::min<uint32_t>(goal->max_spirals, 1000));
    g.target_depth = goal->target_depth;
    const std::string rejected = sm_->start(g, in);
    if (!rejected.empty()) {
      finish(endurance_msgs::DockResult::OUTCOME_REJECTED, rejected);
      server_.setAborted(result, result.message);
      return;
    }
    ros::Rate rate(rate_);
    while (true) {
      if (!ros::ok() || server_.isPreemptRequested()) {
        in = snapshot(&odom_fresh);
        finish(endurance_msgs::DockResult::OUTCOME_PREEMPTED, "preempted: hovering");
        server_.setPreempted(result, result.message);
        return;
      }
      in = snapshot(&odom_fresh);
      if (!odom_fresh) {
        finish(endurance_msgs::DockResult::OUTCOME_ABORTED_LOST,
               "nav/odom older than " + std::to_string(odom_timeout_) + " s: hovering");
        server_.setAborted(result, result.message);
        return;
      }
      const DockCommand cmd = sm_->step(in);
      if (sm_->state() == DockState::kDone) {
        const std::string msg = sm_->message();
        finish(endurance_msgs::DockResult::OUTCOME_SUCCEEDED, msg);
        server_.setSucceeded(result, msg);
        return;
      }
      if (sm_->state() == DockState::kAborted) {
        const uint8_t outcome = sm_->abortCause() == AbortCause::kNotFound
                                    ? endurance_msgs::DockResult::OUTCOME_ABORTED_NOT_FOUND
                                    : endurance_msgs::DockResult::OUTCOME_ABORTED_LOST;
        const std::string msg = sm_->message();
        finish(outcome, msg);
        server_.setAborted(result, msg);
        return;
      }
      publish(cmd);
      endurance_msgs::DockFeedback fb;
      fb.state = toString(cmd.state);
      fb.spiral_index = static_cast<uint32_t>(cmd.spiral_index);
      fb.spiral_radius = cmd.spiral_radius;
      fb.light_found = in.light_found;
      fb.theta_x = in.theta_x;
      fb.theta_y = in.theta_y;
      fb.depth = in.depth;
      server_.publishFeedback(fb);
      rate.sleep();
    }
  }

  ros::NodeHandle nh_;
  actionlib::SimpleActionServer<endurance_msgs::DockAction> server_;
  std::unique_ptr<DockingStateMachine> sm_;
  ros::Publisher cmd_pub_;
  ros::Subscriber odom_sub_, status_sub_, light_sub_;
  std::mutex mutex_;
  DockInput in_;
  endurance_msgs::LightTarget light_;
  ros::Time odom_time_, light_time_;
  bool have_odom_ = false;
  double distance_travelled_ = 0.0;
  Eigen::Vector2d hole_{0.0, 0.0};
  double rate_ = 10.0;
  double light_timeout_ = 1.0;
  double odom_timeout_ = 1.0;
};

}  // namespace endurance_dock

int main(int argc, char** argv) {
  ros::init(argc, argv, "dock_server");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::unique_ptr<endurance_dock::DockServer> server;
  try {
    server = std::make_unique<endurance_dock::DockServer>(nh, pnh, "dock");
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("dock_server: bad parameter: %s", e.what());
    return 1;
  }
  ros::AsyncSpinner spinner(2);  // callbacks keep flowing while the action executes
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
