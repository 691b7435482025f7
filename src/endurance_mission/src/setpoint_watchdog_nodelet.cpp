// Thin nodelet around SetpointWatchdog: every setpoint on cmd/velocity is checked against the
// envelope, the survey map and the last odometry, and passes on cmd/velocity_checked (the
// controller's input) changed only as far as a rule requires.
#include <diagnostic_updater/diagnostic_updater.h>
#include <endurance_msgs/VelocitySetpoint.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <array>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <string>

#include "endurance_common/ros_params.h"
#include "endurance_common/yaml_params.h"
#include "endurance_mission/envelope_params.h"
#include "endurance_mission/setpoint_watchdog.h"
#include "endurance_mission/survey_map.h"

namespace endurance_mission {

class SetpointWatchdogNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      start();
    } catch (const std::exception& e) {
      endurance_common::failStartup(getName(), "setpoint watchdog", e);
    }
  }

  void start() {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    using endurance_common::Range;
    endurance_common::ParamReader params = endurance_common::privateParams(pnh);
    const std::string world_file = params.requiredText("world_file",
                                                       "a path to the lake's world file, e.g. "
                                                       "config/lake/west_lake_bonney.yaml");
    WatchdogConfig cfg;
    cfg.odom_timeout = params.number("odom_timeout", cfg.odom_timeout, 0.01, 10.0, "s");
    cfg.lookahead = params.number("lookahead", cfg.lookahead, Range::aboveTo(0.0, 30.0), "s");
    // The envelope from ~envelope_file (config/mission_envelope.yaml) or, without one, from the
    // same keys in the private namespace (~max_transit_depth, ...).
    const std::string envelope_file = params.text("envelope_file", "");
    if (!envelope_file.empty()) {
      endurance_common::ParamReader file(endurance_common::loadYamlFile(envelope_file),
                                         envelope_file + ": ");
      cfg.envelope = readEnvelope(file);
      const std::string unread = file.unreadMessage();
      if (!unread.empty()) NODELET_WARN("%s", unread.c_str());
    } else {
      cfg.envelope = readEnvelope(params);
    }
    params.markRead("diagnostic_period");  // diagnostic_updater's own
    auto map = std::make_shared<SurveyMap>(SurveyMap::load(world_file));
    watchdog_ = std::make_unique<SetpointWatchdog>(map, cfg);

    pub_ = nh.advertise<endurance_msgs::VelocitySetpoint>("cmd/velocity_checked", 10);
    pub_event_ = nh.advertise<std_msgs::String>("watchdog/event", 10, true);
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    updater_->setHardwareID("setpoint watchdog");
    updater_->add("setpoint watchdog", this, &SetpointWatchdogNodelet::diagnose);
    sub_odom_ = nh.subscribe("odom", 10, &SetpointWatchdogNodelet::odomCb, this,
                             ros::TransportHints().tcpNoDelay());
    sub_sp_ = nh.subscribe("cmd/velocity", 10, &SetpointWatchdogNodelet::setpointCb, this,
                           ros::TransportHints().tcpNoDelay());
    diag_timer_ = nh.createTimer(ros::Duration(0.5), [this](const ros::TimerEvent&) {
      std::lock_guard<std::mutex> lock(mutex_);
      updater_->update();
    });
    NODELET_INFO(
        "checking cmd/velocity -> cmd/velocity_checked: depth %.1f-%.1f m, %.2f m/s, "
        "shore %.0f m, glacier %.0f m, hole zone %.0f m, look-ahead %.1f s, odometry "
        "timeout %.2f s",
        cfg.envelope.min_transit_depth, cfg.envelope.max_transit_depth,
        cfg.envelope.max_transit_speed, cfg.envelope.shore_keep_out, cfg.envelope.glacier_keep_out,
        cfg.envelope.hole_zone_radius, cfg.lookahead, cfg.odom_timeout);
    endurance_common::warnUnread(params, getName());
  }

  void odomCb(const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& p = m->pose.pose;
    const auto& q = p.orientation;
    const double yaw =
        std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    if (!watchdog_->updateOdometry(ros::Time::now().toSec(),
                                   Eigen::Vector3d(p.position.x, p.position.y, p.position.z),
                                   yaw)) {
      NODELET_WARN_THROTTLE(5.0, "odometry with non-finite values ignored");
    }
  }

  void setpointCb(const endurance_msgs::VelocitySetpoint::ConstPtr& m) {
    WatchdogSetpoint in;
    in.surge = m->surge;
    in.sway = m->sway;
    in.heave = m->heave;
    in.yaw_rate = m->yaw_rate;
    in.depth_mode = m->depth_mode;
    in.depth = m->depth;
    in.heading_mode = m->heading_mode;
    in.heading = m->heading;
    WatchdogVerdict v;
    const ros::Time now = ros::Time::now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      v = watchdog_->check(in, now.toSec());
      report(v, now);
    }
    endurance_msgs::VelocitySetpoint out;
    out.header = m->header;
    out.surge = v.setpoint.surge;
    out.sway = v.setpoint.sway;
    out.heave = v.setpoint.heave;
    out.yaw_rate = v.setpoint.yaw_rate;
    out.depth_mode = v.setpoint.depth_mode;
    out.depth = v.setpoint.depth;
    out.heading_mode = v.setpoint.heading_mode;
    out.heading = v.setpoint.heading;
    pub_.publish(out);
  }

  // Logs each rule at most once a second and publishes an event when a rule starts to act (it did
  // not act on the previous setpoint), so that a stream of setpoints makes one event per episode.
  // Called with the mutex held.
  void report(const WatchdogVerdict& v, const ros::Time& now) {
    std::array<bool, kWatchdogRuleCount> acting{};
    for (std::size_t i = 0; i < v.rules.size(); ++i) {
      const int r = static_cast<int>(v.rules[i]);
      acting[r] = true;
      const std::string line = std::string(ruleName(v.rules[i])) + ": " + v.reasons[i];
      if (last_log_[r].isZero() || (now - last_log_[r]).toSec() >= 1.0 || now < last_log_[r]) {
        NODELET_WARN("setpoint changed: %s (%lu times)", line.c_str(),
                     static_cast<unsigned long>(watchdog_->count(v.rules[i])));
        last_log_[r] = now;
      }
      if (!was_acting_[r]) {
        std_msgs::String e;
        e.data = line;
        pub_event_.publish(e);
      }
      last_reason_ = line;
    }
    was_acting_ = acting;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    const double now = ros::Time::now().toSec();
    const std::uint64_t changed = watchdog_->changedCount();
    const bool stale = watchdog_->checked() > 0 && !watchdog_->odometryFresh(now);
    if (stale) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                   "no fresh odometry: only the safe setpoint passes");
    } else if (changed > changed_at_last_report_) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                   "setpoints changed to keep the envelope: " + last_reason_);
    } else {
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "setpoints inside the envelope");
    }
    changed_at_last_report_ = changed;
    stat.add("setpoints checked", watchdog_->checked());
    stat.add("setpoints changed", changed);
    for (int r = 0; r < kWatchdogRuleCount; ++r) {
      const auto rule = static_cast<WatchdogRule>(r);
      stat.add(std::string("changed by ") + ruleName(rule), watchdog_->count(rule));
    }
    const double age = watchdog_->odometryAge(now);
    stat.add("odometry age [s]", std::isfinite(age) ? std::to_string(age) : "none yet");
    stat.add("last change", last_reason_.empty() ? "none" : last_reason_);
  }

  std::unique_ptr<SetpointWatchdog> watchdog_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  std::mutex mutex_;
  std::array<bool, kWatchdogRuleCount> was_acting_{};
  std::array<ros::Time, kWatchdogRuleCount> last_log_{};
  std::string last_reason_;
  std::uint64_t changed_at_last_report_ = 0;
  ros::Publisher pub_, pub_event_;
  ros::Subscriber sub_odom_, sub_sp_;
  ros::Timer diag_timer_;
};

}  // namespace endurance_mission

PLUGINLIB_EXPORT_CLASS(endurance_mission::SetpointWatchdogNodelet, nodelet::Nodelet)
