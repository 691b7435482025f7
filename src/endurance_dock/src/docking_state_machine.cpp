#include "endurance_dock/docking_state_machine.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace endurance_dock {

const char* toString(DockState state) {
  switch (state) {
    case DockState::kIdle:
      return "IDLE";
    case DockState::kSearch:
      return "SEARCH";
    case DockState::kTrack:
      return "TRACK";
    case DockState::kAscend:
      return "ASCEND";
    case DockState::kDescend:
      return "DESCEND";
    case DockState::kDone:
      return "DONE";
    case DockState::kAborted:
      return "ABORTED";
  }
  return "UNKNOWN";
}

std::string DockParams::validate() const {
  std::string e = spiral.validate();
  if (e.empty()) e = lateral.validate();
  if (e.empty()) e = vertical.validate();
  if (!e.empty()) return e;
  std::ostringstream os;
  if (!(ice_depth > 0.0) || !(ice_depth <= 50.0)) {
    os << "ice_depth = " << ice_depth << " m is outside (0, 50]";
  } else if (!(light_depth >= -10.0) || !(light_depth < surface_depth)) {
    os << "light_depth = " << light_depth << " m is outside [-10, surface_depth)";
  } else if (!(surface_depth >= 0.0) || !(surface_depth < ice_depth)) {
    os << "surface_depth = " << surface_depth << " m is outside [0, ice_depth)";
  } else if (!(descend_depth > ice_depth) || !(descend_depth <= 1000.0)) {
    os << "descend_depth = " << descend_depth << " m is outside (ice_depth, 1000]";
  } else if (!(search_speed > 0.0) || !(search_speed <= 3.0)) {
    os << "search_speed = " << search_speed << " m/s is outside (0, 3]";
  } else if (!(waypoint_tolerance > 0.0) || !(waypoint_tolerance <= 10.0)) {
    os << "waypoint_tolerance = " << waypoint_tolerance << " m is outside (0, 10]";
  } else if (!(lost_timeout > 0.0) || !(lost_timeout <= 600.0)) {
    os << "lost_timeout = " << lost_timeout << " s is outside (0, 600]";
  } else if (!(max_light_age > 0.0) || !(max_light_age <= 60.0)) {
    os << "max_light_age = " << max_light_age << " s is outside (0, 60]";
  } else if (!(camera_height >= -5.0) || !(camera_height <= 5.0)) {
    os << "camera_height = " << camera_height << " m is outside [-5, 5]";
  } else if (!(hull_top >= 0.0) || !(hull_top <= 5.0)) {
    os << "hull_top = " << hull_top << " m is outside [0, 5]";
  }
  return os.str();
}

DockingStateMachine::DockingStateMachine(const DockParams& params)
    : params_(params),
      planner_(params.spiral),
      lateral_(params.lateral),
      vertical_(params.vertical) {
  const std::string error = params.validate();
  if (!error.empty()) {
    throw std::invalid_argument(error);
  }
}

void DockingStateMachine::abort(AbortCause cause, const std::string& message) {
  state_ = DockState::kAborted;
  cause_ = cause;
  message_ = message;
}

std::string DockingStateMachine::start(const DockGoal& goal, const DockInput& now) {
  goal_ = goal;
  cause_ = AbortCause::kNone;
  message_.clear();
  spirals_flown_ = 0;
  spiral_index_ = 0;
  sum_sq_offset_ = 0.0;
  n_offset_ = 0;
  lateral_.reset();
  vertical_.reset();
  std::ostringstream os;
  if (!goal.hole.allFinite()) {
    os << "goal hole position must be finite";
  } else if (!(goal.search_radius_max >= 0.0) ||
             !(goal.search_radius_max <= params_.spiral.max_radius)) {
    os << "search_radius_max = " << goal.search_radius_max << " m is outside [0, "
       << params_.spiral.max_radius << "]";
  } else if (goal.max_spirals < 0 || goal.max_spirals > 20) {
    os << "max_spirals = " << goal.max_spirals << " is outside [0, 20]";
  } else if (!(goal.distance_travelled >= 0.0) || !std::isfinite(goal.distance_travelled)) {
    os << "distance_travelled = " << goal.distance_travelled << " m must be finite and >= 0";
  } else if (goal.mode == DockMode::kDescend && goal.target_depth != 0.0 &&
             !(goal.target_depth > params_.ice_depth && goal.target_depth <= 1000.0)) {
    os << "target_depth = " << goal.target_depth
       << " m is outside (ice_depth = " << params_.ice_depth << ", 1000] (0 = default)";
  } else if (!std::isfinite(now.depth) || !now.position.allFinite()) {
    os << "vehicle state is not finite";
  }
  if (!os.str().empty()) {
    abort(AbortCause::kRejected, os.str());
    return message_;
  }
  max_spirals_ = goal.max_spirals > 0 ? goal.max_spirals : params_.spiral.max_spirals;
  if (goal_.mode == DockMode::kDescend && goal_.target_depth == 0.0) {
    goal_.target_depth = params_.descend_depth;
  }
  last_seen_ = now.stamp;
  hold_depth_ = now.depth;
  if (goal.mode == DockMode::kDescend) {
    // Leaving the hole: the light is overhead already.
    state_ = DockState::kTrack;
  } else {
    beginSpiral(goal.hole, now.depth);
    state_ = DockState::kSearch;
  }
  return std::string();
}

void DockingStateMachine::beginSpiral(const Eigen::Vector2d& centre, double depth) {
  search_depth_ = depth;
  const double range_to_ice = std::max(0.0, depth - params_.ice_depth);  // [m] camera to ice
  const double b = planner_.armSpacing(range_to_ice);
  if (goal_.search_radius_max > 0.0) {
    spiral_radius_ =
        std::min(params_.spiral.max_radius,
                 goal_.search_radius_max * std::pow(params_.spiral.restart_growth, spiral_index_));
  } else {
    spiral_radius_ = planner_.maxRadius(goal_.distance_travelled, spiral_index_);
  }
  path_ = planner_.plan(centre, b, spiral_radius_);
  waypoint_ = 0;
}

DockCommand DockingStateMachine::hover(const DockInput& in) const {
  DockCommand cmd;
  cmd.state = state_;
  cmd.vertical = DockCommand::Vertical::kHold;
  cmd.hold_depth = std::isfinite(hold_depth_) ? hold_depth_ : in.depth;
  cmd.spiral_index = spiral_index_;
  cmd.spiral_radius = spiral_radius_;
  return cmd;
}

DockCommand DockingStateMachine::preempt(const DockInput& in) {
  hold_depth_ = in.depth;
  abort(AbortCause::kPreempted, "preempted: hovering at the current depth");
  return hover(in);
}

DockCommand DockingStateMachine::centreOnLight(const DockInput& in) {
  DockCommand cmd = hover(in);
  const Eigen::Vector2d v = lateral_.update(in.theta_x, in.theta_y, in.stamp);
  cmd.surge = v.x();
  cmd.sway = v.y();
  return cmd;
}

Eigen::Vector2d DockingStateMachine::offsetFromLight(const DockInput& in, const DockParams& p) {
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(in.yaw, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(in.pitch, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(in.roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  // Line of sight in base_link: optical x = base +y, optical y = base -x (mount_yaw = 0), then
  // the image top turned by mount_yaw about base_link z.
  const Eigen::Vector3d d_base(-std::tan(in.theta_y), std::tan(in.theta_x), 1.0);
  const double c = std::cos(p.lateral.mount_yaw), s = std::sin(p.lateral.mount_yaw);
  const Eigen::Vector3d d_mount(c * d_base.x() - s * d_base.y(), s * d_base.x() + c * d_base.y(),
                                1.0);
  const Eigen::Vector3d d = r * d_mount;
  const Eigen::Vector3d cam = r * Eigen::Vector3d(0.0, 0.0, p.camera_height);  // from base_link
  const double rise = -p.light_depth - (-in.depth + cam.z());  // [m] light above the camera
  if (!(d.z() > 1e-6) || !(rise > 0.0)) {
    return Eigen::Vector2d(std::nan(""), std::nan(""));
  }
  const double k = rise / d.z();
  return -(cam.head<2>() + k * d.head<2>());
}

double DockingStateMachine::lateralSigma() const {
  return n_offset_ > 0 ? std::sqrt(sum_sq_offset_ / n_offset_) : 0.0;
}

DockCommand DockingStateMachine::step(const DockInput& in) {
  if (state_ == DockState::kIdle || state_ == DockState::kDone || state_ == DockState::kAborted) {
    return hover(in);
  }
  if (!std::isfinite(in.depth) || !in.position.allFinite() || !std::isfinite(in.stamp)) {
    abort(AbortCause::kLost, "vehicle state became non-finite: hovering");
    return hover(in);
  }
  // A stale answer (the track's last observation too old) is no light; the lost timer runs from
  // the last observation, not from the last answer.
  const bool light = in.light_found && std::isfinite(in.light_age) && in.light_age >= 0.0 &&
                     in.light_age <= params_.max_light_age;
  if (light) {
    last_seen_ = std::max(last_seen_, in.stamp - in.light_age);
  }
  const bool lost = in.stamp - last_seen_ > params_.lost_timeout;
  const bool in_hole = in.depth < params_.ice_depth;

  switch (state_) {
    case DockState::kSearch: {
      if (light) {
        state_ = DockState::kTrack;
        hold_depth_ = in.depth;
        lateral_.reset();
        return centreOnLight(in);
      }
      while (waypoint_ < path_.size() &&
             (path_[waypoint_] - in.position).norm() < params_.waypoint_tolerance) {
        ++waypoint_;
      }
      if (waypoint_ >= path_.size()) {
        ++spirals_flown_;
        ++spiral_index_;
        if (spiral_index_ >= max_spirals_) {
          std::ostringstream os;
          os << "light not found after " << spirals_flown_ << " spiral(s) out to " << spiral_radius_
             << " m around (" << goal_.hole.x() << ", " << goal_.hole.y() << ")";
          hold_depth_ = in.depth;
          abort(AbortCause::kNotFound, os.str());
          return hover(in);
        }
        beginSpiral(goal_.hole, search_depth_);
      }
      const Eigen::Vector2d d = path_[waypoint_] - in.position;  // map frame
      const double dist = d.norm();
      const double speed = std::min(params_.search_speed, dist);
      const Eigen::Vector2d dir = dist > 1e-9 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d::Zero();
      const double c = std::cos(in.yaw);
      const double s = std::sin(in.yaw);
      DockCommand cmd;
      cmd.state = state_;
      cmd.surge = speed * (c * dir.x() + s * dir.y());
      cmd.sway = speed * (-s * dir.x() + c * dir.y());
      cmd.vertical = DockCommand::Vertical::kHold;
      cmd.hold_depth = search_depth_;
      cmd.spiral_index = spiral_index_;
      cmd.spiral_radius = spiral_radius_;
      return cmd;
    }
    case DockState::kTrack: {
      if (lost) {
        if (goal_.mode == DockMode::kAscend && !in_hole) {
          // Search again around where the light was last seen, without counting a spiral.
          state_ = DockState::kSearch;
          beginSpiral(in.position, in.depth);
          return hover(in);
        }
        std::ostringstream os;
        os << "light lost for more than " << params_.lost_timeout << " s at depth " << in.depth
           << " m";
        hold_depth_ = in.depth;
        abort(AbortCause::kLost, os.str());
        return hover(in);
      }
      if (!light) {
        return hover(in);  // blink gap or brief drop: hold still, keep the tracker's memory
      }
      const bool centred =
          VerticalPid::isCentred(in.theta_x, in.theta_y, params_.vertical.centre_gate);
      if (centred) {
        state_ = goal_.mode == DockMode::kAscend ? DockState::kAscend : DockState::kDescend;
        vertical_.reset();
      }
      return centreOnLight(in);
    }
    case DockState::kAscend:
    case DockState::kDescend: {
      const bool ascend = state_ == DockState::kAscend;
      if (ascend && in.depth <= params_.surface_depth) {
        state_ = DockState::kDone;
        message_ = "reached the surface";
        hold_depth_ = in.depth;
        return hover(in);
      }
      if (!ascend && in.depth >= goal_.target_depth) {
        state_ = DockState::kDone;
        message_ = "reached the target depth below the ice";
        hold_depth_ = in.depth;
        return hover(in);
      }
      if (lost) {
        if (!in_hole) {
          state_ = DockState::kTrack;
          hold_depth_ = in.depth;
          return hover(in);
        }
        std::ostringstream os;
        os << "light lost for more than " << params_.lost_timeout << " s inside the hole at depth "
           << in.depth << " m";
        hold_depth_ = in.depth;
        abort(AbortCause::kLost, os.str());
        return hover(in);
      }
      if (!light) {
        // Between blinks the tracker still reports the light; a real gap: hold, no heave.
        hold_depth_ = in.depth;
        DockCommand cmd = hover(in);
        if (!ascend) {
          cmd.vertical = DockCommand::Vertical::kIdle;
        }
        return cmd;
      }
      DockCommand cmd = centreOnLight(in);
      // Inside the hole only: the hull top above the ice underside, where the clearance is.
      if (in.depth - params_.hull_top < params_.ice_depth) {
        const Eigen::Vector2d off = offsetFromLight(in, params_);
        if (off.allFinite()) {
          sum_sq_offset_ += off.squaredNorm();
          ++n_offset_;
        }
      }
      if (ascend) {
        const bool centred =
            VerticalPid::isCentred(in.theta_x, in.theta_y, params_.vertical.centre_gate);
        const double heave = vertical_.update(in.depth, 0.0, centred, in.stamp);
        if (centred) {
          cmd.vertical = DockCommand::Vertical::kVelocity;
          cmd.heave = heave;
        } else {
          hold_depth_ = in.depth;
          cmd.vertical = DockCommand::Vertical::kHold;
          cmd.hold_depth = in.depth;
        }
      } else {
        cmd.vertical = DockCommand::Vertical::kIdle;  // the weight takes the vehicle down
      }
      return cmd;
    }
    default:
      return hover(in);
  }
}

}  // namespace endurance_dock
