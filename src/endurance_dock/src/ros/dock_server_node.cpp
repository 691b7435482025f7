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
//             config/dock.yaml).

#include <actionlib/server/simple_action_server.h>
#include <endurance_msgs/DockAction.h>
#include <endurance_msgs/LightTarget.h>
#include <endurance_msgs/NavStatus.h>
#include <endurance_msgs/VelocitySetpoint.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <iomanip>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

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
    pnh.param("map_frame", map_frame_, map_frame_);
    pnh.param("hole_frame", hole_frame_, hole_frame_);
    pnh.param("hole_tf_timeout", hole_tf_timeout_, hole_tf_timeout_);
    pnh.param("hold_after", hold_after_, hold_after_);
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
    if (map_frame_.empty() || hole_frame_.empty()) {
      throw std::invalid_argument("~map_frame and ~hole_frame must be frame names (non-empty)");
    }
    if (!(hole_tf_timeout_ >= 0.0 && hole_tf_timeout_ <= 10.0)) {
      throw std::invalid_argument("~hole_tf_timeout = " + std::to_string(hole_tf_timeout_) +
                                  " s is outside [0, 10]");
    }
    if (!(hold_after_ >= 0.0 && hold_after_ <= 60.0)) {
      throw std::invalid_argument("~hold_after = " + std::to_string(hold_after_) +
                                  " s is outside [0, 60]");
    }
    params_ = p;
    sm_ = std::make_unique<DockingStateMachine>(p);  // throws naming the bad field
    cmd_pub_ = nh_.advertise<endurance_msgs::VelocitySetpoint>("cmd/velocity", 10);
    odom_sub_ = nh_.subscribe("nav/odom", 20, &DockServer::odomCb, this);
    status_sub_ = nh_.subscribe("nav/status", 5, &DockServer::statusCb, this);
    light_sub_ = nh_.subscribe("light_target", 20, &DockServer::lightCb, this);
    planned_pub_ = pnh.advertise<nav_msgs::Path>("planned_spiral", 1, true);
    flown_pub_ = pnh.advertise<nav_msgs::Path>("flown_path", 1, true);
    markers_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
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
        ps.pose.position.x = p.x();
        ps.pose.position.y = p.y();
        ps.pose.position.z = -in.depth;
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
      ps.pose.position.x = here.x();
      ps.pose.position.y = here.y();
      ps.pose.position.z = here.z();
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
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("dock_server: bad parameter: %s", e.what());
    return 1;
  }
  ros::AsyncSpinner spinner(2);  // callbacks keep flowing while the action executes
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
