// dock_server: the endurance_msgs/Dock action (modes ASCEND and DESCEND), a thin wrapper over
// DockingStateMachine.
//
// Subscribes  nav/odom (nav_msgs/Odometry, map frame, z up: depth = -z), nav/status
//             (endurance_msgs/NavStatus: distance travelled), light_target
//             (endurance_msgs/LightTarget from the light detector)
// Publishes   cmd/velocity (endurance_msgs/VelocitySetpoint) while a goal runs, and a hover
//             setpoint (zero surge/sway, hold depth) on every exit: success, abort, preempt
//             (after a preempt or abort repeated for ~hold_after s so the vehicle comes to rest);
//             for the operator ~planned_spiral and ~flown_path (nav_msgs/Path, map) and
//             ~markers (visualization_msgs/MarkerArray: docking state, expected light, hole axis).
// tf          map -> melt_hole at every goal (the hole is defined once, in config/frames.yaml);
//             ~hole_x, ~hole_y are only the fallback when that transform is missing (logged).
// Parameters  ~map_frame, ~hole_frame, ~hole_tf_timeout [s], ~hole_x, ~hole_y [m] in map;
//             ~control_rate [Hz]; ~light_timeout, ~odom_timeout [s]; the DockParams fields (see
//             config/dock.yaml). A light_target whose age (+ the time since it arrived) exceeds
//             ~max_light_age is stale and treated as no light.

#include <actionlib/server/simple_action_server.h>
#include <endurance_msgs/DockAction.h>
#include <endurance_msgs/LightTarget.h>
#include <endurance_msgs/NavStatus.h>
#include <endurance_msgs/VelocitySetpoint.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2/utils.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "endurance_common/ros_params.h"
#include "endurance_dock/docking_state_machine.h"
#include "endurance_dock/ros/markers.h"

namespace endurance_dock {

class DockServer {
 public:
  DockServer(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
      : nh_(nh),
        tf_listener_(tf_buffer_),
        server_(
            nh, name, [this](const endurance_msgs::DockGoalConstPtr& g) { execute(g); }, false) {
    using endurance_common::Range;
    endurance_common::ParamReader params = endurance_common::privateParams(pnh);
    // The ranges of DockParams::validate() (and of its spiral, lateral and vertical parts); the
    // fields that depend on each other are checked against the values read before them.
    DockParams p;
    p.ice_depth = params.number("ice_depth", p.ice_depth, Range::aboveTo(0.0, 50.0), "m");
    p.surface_depth = params.number("surface_depth", p.surface_depth,
                                    Range{0.0, p.ice_depth, false, true}, "m (below ice_depth)");
    p.light_depth =
        params.number("light_depth", p.light_depth, Range{-10.0, p.surface_depth, false, true},
                      "m (above surface_depth)");
    p.descend_depth = params.number("descend_depth", p.descend_depth,
                                    Range::aboveTo(p.ice_depth, 1000.0), "m (below ice_depth)");
    p.search_speed = params.number("search_speed", p.search_speed, Range::aboveTo(0.0, 3.0), "m/s");
    p.waypoint_tolerance =
        params.number("waypoint_tolerance", p.waypoint_tolerance, Range::aboveTo(0.0, 10.0), "m");
    p.lost_timeout = params.number("lost_timeout", p.lost_timeout, Range::aboveTo(0.0, 600.0), "s");
    p.max_light_age =
        params.number("max_light_age", p.max_light_age, Range::aboveTo(0.0, 60.0), "s");
    p.camera_height = params.number("camera_height", p.camera_height, -5.0, 5.0, "m");
    p.hull_top = params.number("hull_top", p.hull_top, 0.0, 5.0, "m");
    SpiralParams& sp = p.spiral;
    sp.camera_fov =
        params.number("spiral/camera_fov", sp.camera_fov, Range{0.01, 3.0, true, true}, "rad");
    sp.overlap = params.number("spiral/overlap", sp.overlap, 0.0, 0.9);
    sp.max_arm_spacing = params.number("spiral/max_arm_spacing", sp.max_arm_spacing,
                                       Range::aboveTo(0.0, 100.0), "m");
    sp.min_arm_spacing =
        params.number("spiral/min_arm_spacing", sp.min_arm_spacing,
                      Range::aboveTo(0.0, sp.max_arm_spacing), "m (at most max_arm_spacing)");
    sp.drift_fraction = params.number("spiral/drift_fraction", sp.drift_fraction, 0.0, 0.2);
    sp.drift_sigmas = params.number("spiral/drift_sigmas", sp.drift_sigmas, 1.0, 10.0);
    sp.max_radius =
        params.number("spiral/max_radius", sp.max_radius, Range::aboveTo(0.0, 1000.0), "m");
    sp.min_radius = params.number("spiral/min_radius", sp.min_radius,
                                  Range::aboveTo(0.0, sp.max_radius), "m (at most max_radius)");
    sp.restart_growth = params.number("spiral/restart_growth", sp.restart_growth, 1.0, 10.0);
    sp.max_spirals = static_cast<int>(params.integer("spiral/max_spirals", sp.max_spirals, 1, 20));
    sp.waypoint_spacing =
        params.number("spiral/waypoint_spacing", sp.waypoint_spacing, 0.05, 10.0, "m");
    LateralParams& lat = p.lateral;
    lat.kp = params.number("lateral/kp", lat.kp, 0.0, 100.0, "m/s per rad");
    lat.kd = params.number("lateral/kd", lat.kd, 0.0, 100.0, "m/s per rad/s");
    lat.max_speed =
        params.number("lateral/max_speed", lat.max_speed, Range::aboveTo(0.0, 5.0), "m/s");
    lat.mount_yaw =
        params.number("lateral/mount_yaw", lat.mount_yaw, -2.0 * M_PI, 2.0 * M_PI, "rad");
    VerticalParams& ver = p.vertical;
    ver.kp = params.number("vertical/kp", ver.kp, 0.0, 100.0, "m/s per m");
    ver.ki = params.number("vertical/ki", ver.ki, 0.0, 100.0, "m/s per m s");
    ver.kd = params.number("vertical/kd", ver.kd, 0.0, 100.0, "m/s per m/s");
    ver.max_speed =
        params.number("vertical/max_speed", ver.max_speed, Range::aboveTo(0.0, 5.0), "m/s");
    ver.centre_gate =
        params.number("vertical/centre_gate", ver.centre_gate, Range::aboveTo(0.0, 1.0), "rad");
    hole_.x() = params.number("hole_x", 0.0, Range::any(), "m");
    hole_.y() = params.number("hole_y", 0.0, Range::any(), "m");
    map_frame_ = params.frame("map_frame", map_frame_);
    hole_frame_ = params.frame("hole_frame", hole_frame_);
    hole_tf_timeout_ = params.number("hole_tf_timeout", hole_tf_timeout_, 0.0, 10.0, "s");
    hold_after_ = params.number("hold_after", hold_after_, 0.0, 60.0, "s");
    rate_ = params.number("control_rate", 10.0, 1.0, 100.0, "Hz");
    light_timeout_ = params.number("light_timeout", 1.0, Range::aboveTo(0.0, 10.0), "s");
    odom_timeout_ = params.number("odom_timeout", 1.0, Range::aboveTo(0.0, 10.0), "s");
    params_ = p;
    sm_ = std::make_unique<DockingStateMachine>(p);  // throws naming the bad field
    cmd_pub_ = nh_.advertise<endurance_msgs::VelocitySetpoint>("cmd/velocity", 10);
    odom_sub_ = nh_.subscribe("nav/odom", 20, &DockServer::odomCb, this);
    status_sub_ = nh_.subscribe("nav/status", 5, &DockServer::statusCb, this);
    light_sub_ = nh_.subscribe("light_target", 20, &DockServer::lightCb, this);
    planned_pub_ = pnh.advertise<nav_msgs::Path>("planned_spiral", 1, true);
    flown_pub_ = pnh.advertise<nav_msgs::Path>("flown_path", 1, true);
    markers_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
    endurance_common::warnUnread(params, ros::this_node::getName());
    server_.start();  // last: everything it uses exists
  }

 private:
  void odomCb(const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    in_.position = Eigen::Vector2d(m->pose.pose.position.x, m->pose.pose.position.y);
    in_.depth = -m->pose.pose.position.z;
    double yaw = 0.0, pitch = 0.0, roll = 0.0;
    tf2::getEulerYPR(m->pose.pose.orientation, yaw, pitch, roll);
    in_.yaw = yaw;
    in_.pitch = pitch;
    in_.roll = roll;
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

  // Where the stack believes the hole is: map -> melt_hole from tf (config/frames.yaml through
  // frame_publisher), or the ~hole_x, ~hole_y fallback when that transform is missing.
  Eigen::Vector2d holePosition() {
    try {
      const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(
          map_frame_, hole_frame_, ros::Time(0), ros::Duration(hole_tf_timeout_));
      const Eigen::Vector2d h(t.transform.translation.x, t.transform.translation.y);
      if (h.allFinite()) {
        ROS_INFO("dock_server: hole at (%.2f, %.2f) m from tf %s -> %s", h.x(), h.y(),
                 map_frame_.c_str(), hole_frame_.c_str());
        return h;
      }
      ROS_WARN("dock_server: tf %s -> %s is not finite", map_frame_.c_str(), hole_frame_.c_str());
    } catch (const tf2::TransformException& e) {
      ROS_WARN("dock_server: no tf %s -> %s (%s): using ~hole_x, ~hole_y = (%.2f, %.2f) m",
               map_frame_.c_str(), hole_frame_.c_str(), e.what(), hole_.x(), hole_.y());
    }
    return hole_;
  }

  // Planned spiral (republished when the state machine plans a new one) and the flown track.
  void publishPaths(const DockInput& in, const ros::Time& now) {
    const std::vector<Eigen::Vector2d>& path = sm_->spiralPath();
    const bool changed =
        path.size() != planned_.size() ||
        (!path.empty() && (path.front() != planned_.front() || path.back() != planned_.back()));
    if (changed) {
      planned_ = path;
      nav_msgs::Path msg;
      msg.header.stamp = now;
      msg.header.frame_id = map_frame_;
      msg.poses.reserve(path.size());
      for (const Eigen::Vector2d& p : path) {
        geometry_msgs::PoseStamped ps;
        ps.header = msg.header;
        ps.pose.position = tf2::toMsg(Eigen::Vector3d(p.x(), p.y(), -in.depth));
        ps.pose.orientation.w = 1.0;
        msg.poses.push_back(ps);
      }
      planned_pub_.publish(msg);
    }
    const Eigen::Vector3d here(in.position.x(), in.position.y(), -in.depth);
    if (flown_.poses.empty() || (here - last_flown_).norm() >= kFlownSpacing) {
      last_flown_ = here;
      flown_.header.stamp = now;
      flown_.header.frame_id = map_frame_;
      geometry_msgs::PoseStamped ps;
      ps.header = flown_.header;
      ps.pose.position = tf2::toMsg(here);
      ps.pose.orientation.w = 1.0;
      flown_.poses.push_back(ps);
      flown_pub_.publish(flown_);
    }
  }

  // Docking state as text over the vehicle, the expected light and the hole axis (where the
  // stack believes they are, not the simulator's truth).
  void publishMarkers(const std::string& state, const DockInput& in, const Eigen::Vector2d& hole,
                      const ros::Time& now) {
    visualization_msgs::MarkerArray a;
    std_msgs::Header header;
    header.stamp = now;
    header.frame_id = map_frame_;
    // Letters 0.45 m high.
    visualization_msgs::Marker text =
        makeMarker(header, "dock_state", visualization_msgs::Marker::TEXT_VIEW_FACING, 0.45, 1.0f,
                   0.35f, 1.0f, 1.0f);
    text.pose.position.x = in.position.x();
    text.pose.position.y = in.position.y();
    text.pose.position.z = -in.depth + 1.6;  // [m] above the hull top
    std::ostringstream os;
    os << "DOCK " << state;
    if (in.light_found) {
      os << "  light " << std::fixed << std::setprecision(1)
         << 1e3 * std::hypot(in.theta_x, in.theta_y) << " mrad";
    }
    text.text = os.str();
    a.markers.push_back(text);

    // A 0.3 m sphere: drawn larger than the lens.
    visualization_msgs::Marker light = makeMarker(
        header, "dock_light", visualization_msgs::Marker::SPHERE, 0.3, 1.0f, 1.0f, 0.2f, 1.0f);
    light.pose.position.x = hole.x();
    light.pose.position.y = hole.y();
    light.pose.position.z = -params_.light_depth;
    a.markers.push_back(light);

    // Lines 0.05 m wide.
    visualization_msgs::Marker axis =
        makeMarker(header, "dock_hole_axis", visualization_msgs::Marker::LINE_LIST, 0.05, 1.0f,
                   1.0f, 0.2f, 0.8f);
    geometry_msgs::Point top, bottom;
    top.x = bottom.x = hole.x();
    top.y = bottom.y = hole.y();
    top.z = -params_.light_depth;
    bottom.z = -params_.ice_depth - 3.0;  // [m] the axis a few metres below the ice
    axis.points = {top, bottom};
    a.markers.push_back(axis);
    markers_pub_.publish(a);
  }

  // After a preempt or an abort the vehicle may still be moving: keep commanding the hover for
  // ~hold_after seconds (the controller idles the thrusters once setpoints stop), unless a new
  // goal arrives. The result is already sent, so the client does not wait for this.
  void holdAfterExit() {
    ros::Rate rate(rate_);
    const ros::Time end = ros::Time::now() + ros::Duration(hold_after_);
    while (ros::ok() && ros::Time::now() < end && !server_.isNewGoalAvailable()) {
      publish(hover_);
      rate.sleep();
    }
  }

  static const char* outcomeName(uint8_t outcome) {
    switch (outcome) {
      case endurance_msgs::DockResult::OUTCOME_SUCCEEDED:
        return "DONE";
      case endurance_msgs::DockResult::OUTCOME_PREEMPTED:
        return "PREEMPTED, hovering";
      case endurance_msgs::DockResult::OUTCOME_ABORTED_NOT_FOUND:
        return "ABORTED: light not found";
      case endurance_msgs::DockResult::OUTCOME_ABORTED_LOST:
        return "ABORTED: lost";
      default:
        return "REJECTED";
    }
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
    // Age of the light's last observation at this control step: the detector's age at the image
    // plus the time since the message arrived.
    in.light_age = in.light_found && std::isfinite(light_.age)
                       ? std::max(0.0, light_.age) + (now - light_time_).toSec()
                       : 0.0;
    in.theta_x = in.light_found ? light_.theta_x : 0.0;
    in.theta_y = in.light_found ? light_.theta_y : 0.0;
    return in;
  }

  void execute(const endurance_msgs::DockGoalConstPtr& goal) {
    endurance_msgs::DockResult result;
    const ros::Time start = ros::Time::now();
    bool odom_fresh = false;
    DockInput in = snapshot(&odom_fresh);
    DockGoal g;
    g.hole = hole_;
    auto finish = [&](uint8_t outcome, const std::string& message) {
      hover_ = sm_->preempt(in);
      publish(hover_);  // hover, thrusters in a safe state, whatever the exit
      publishMarkers(outcomeName(outcome), in, g.hole, ros::Time::now());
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
    g.mode = goal->mode == endurance_msgs::DockGoal::MODE_DESCEND ? DockMode::kDescend
                                                                  : DockMode::kAscend;
    if (goal->mode > endurance_msgs::DockGoal::MODE_DESCEND) {
      finish(
          endurance_msgs::DockResult::OUTCOME_REJECTED,
          "mode = " + std::to_string(goal->mode) + " is not MODE_ASCEND (0) or MODE_DESCEND (1)");
      server_.setAborted(result, result.message);
      return;
    }
    g.hole = holePosition();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      g.distance_travelled = distance_travelled_;
    }
    g.search_radius_max = goal->search_radius_max;
    g.max_spirals = static_cast<int>(std::min<uint32_t>(goal->max_spirals, 1000));
    g.target_depth = goal->target_depth;
    const std::string rejected = sm_->start(g, in);
    flown_.poses.clear();
    planned_.clear();
    last_state_ = DockState::kIdle;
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
        holdAfterExit();
        return;
      }
      in = snapshot(&odom_fresh);
      if (!odom_fresh) {
        finish(endurance_msgs::DockResult::OUTCOME_ABORTED_LOST,
               "nav/odom older than " + std::to_string(odom_timeout_) + " s: hovering");
        server_.setAborted(result, result.message);
        holdAfterExit();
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
        holdAfterExit();
        return;
      }
      publish(cmd);
      const ros::Time now = ros::Time::now();
      publishPaths(in, now);
      if ((now - last_markers_).toSec() >= kMarkerPeriod || cmd.state != last_state_) {
        publishMarkers(toString(cmd.state), in, g.hole, now);
        last_markers_ = now;
        last_state_ = cmd.state;
      }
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

  static constexpr double kFlownSpacing = 0.1;  // [m] between poses of the flown track
  static constexpr double kMarkerPeriod = 0.5;  // [s] markers at 2 Hz (and on every change)

  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  actionlib::SimpleActionServer<endurance_msgs::DockAction> server_;
  std::unique_ptr<DockingStateMachine> sm_;
  ros::Publisher cmd_pub_;
  ros::Publisher planned_pub_, flown_pub_, markers_pub_;
  ros::Subscriber odom_sub_, status_sub_, light_sub_;
  std::mutex mutex_;
  DockInput in_;
  endurance_msgs::LightTarget light_;
  ros::Time odom_time_, light_time_;
  bool have_odom_ = false;
  double distance_travelled_ = 0.0;
  Eigen::Vector2d hole_{0.0, 0.0};  // [m] fallback when tf has no map -> melt_hole
  std::string map_frame_ = "map";
  std::string hole_frame_ = "melt_hole";
  double hole_tf_timeout_ = 1.0;  // [s] wait for the transform at each goal
  double hold_after_ = 3.0;       // [s] hover kept commanded after a preempt or abort
  DockCommand hover_;
  DockParams params_;
  std::vector<Eigen::Vector2d> planned_;
  nav_msgs::Path flown_;
  Eigen::Vector3d last_flown_ = Eigen::Vector3d::Zero();
  ros::Time last_markers_;
  DockState last_state_ = DockState::kIdle;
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
  } catch (const std::exception& e) {
    try {
      endurance_common::failStartup(ros::this_node::getName(), "docking action server", e);
    } catch (const std::exception&) {
      return 1;  // logged and on /diagnostics
    }
  }
  ros::AsyncSpinner spinner(2);  // callbacks keep flowing while the action executes
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
