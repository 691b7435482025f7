// Sonde winch (Copley servo, ASCII) -> endurance_msgs/SpoolerState on spooler/state, commands
// from endurance_msgs/SpoolerCommand on spooler/command. The drive is polled (position,
// current, event status, latched faults) at ~poll_rate; commands are translated to register
// writes and trajectory starts. Every byte both ways goes to raw/<device_name>.
#include <endurance_msgs/SpoolerCommand.h>
#include <endurance_msgs/SpoolerState.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>

#include "endurance_driver/copley_scheduler.h"
#include "endurance_driver/nodelets/driver_nodelet.h"
#include "endurance_driver/protocol/copley.h"

namespace endurance_driver {

namespace copley = protocol::copley;

class SpoolerDevice : public DriverNodelet {
 protected:
  std::string protocol() const override { return "copley"; }
  std::string defaultFrameId() const override { return "spooler_link"; }
  double defaultExpectedRate() const override { return 10.0; }

  void configure(ros::NodeHandle& nh, endurance_common::ParamReader& params) override {
    counts_per_meter_ = params.number("counts_per_meter", 100000.0, 1.0, 1e9, "counts/m");
    double sign = params.number("payout_sign", 1.0, -1.0, 1.0);
    if (sign == 0.0) {
      throw std::invalid_argument("parameter ~payout_sign must be +1 or -1");
    }
    sign_ = sign > 0 ? 1.0 : -1.0;
    const double poll_period = 1.0 / params.number("poll_rate", 10.0, 0.1, 100.0, "Hz");
    const double reply_timeout = params.number("reply_timeout", 0.5, 0.01, 10.0, "s");
    default_rate_ = params.number("default_max_rate", 0.2, 1e-3, 5.0, "m/s");
    default_accel_ = params.number("default_max_accel", 0.1, 1e-3, 10.0, "m/s^2");
    max_payout_ = params.number("max_payout", 40.0, 0.0, 1000.0, "m");
    stow_tolerance_ = params.number("stow_tolerance", 0.02, 0.0, 1.0, "m");
    node_ = static_cast<int>(params.integer("node_id", -1, -1, 127));
    scheduler_ = std::make_unique<CopleyScheduler>(poll_period, reply_timeout, node_);
    state_pub_ = nh.advertise<endurance_msgs::SpoolerState>("spooler/state", 20);
    command_sub_ = nh.subscribe("spooler/command", 10, &SpoolerDevice::commandCb, this);
  }

  void handleBytes(const std::uint8_t* data, std::size_t n, const ros::Time& arrival) override {
    std::vector<copley::Reply> out;
    parser_.feed(data, n, out);
    for (const auto& r : out) {
      if (r.type == copley::Reply::Type::kError) {
        ++drive_errors_;
        NODELET_WARN_THROTTLE(5.0, "%s: drive answered error %d to %s", device_name_.c_str(),
                              r.error_code,
                              r.has_command ? copley::encodeCommand(r.command).c_str() : "?");
      }
      state_.apply(r);
      if (CopleyScheduler::readsPosition(r)) {
        position_arrival_ = arrival;  // the payout's time of validity, not the cycle's end
      }
      const bool completes = r.has_command && CopleyScheduler::completesPoll(r.command);
      if (completes) {
        publishState(position_arrival_.isZero() ? arrival : position_arrival_);
        frameDecoded(arrival);
      }
      scheduler_->replies(ros::WallTime::now().toSec(), completes);
    }
  }

  void onIdle(const ros::Time& now) override {
    std::deque<copley::Command> queued;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queued.swap(commands_);
    }
    CopleyScheduler::Step step =
        scheduler_->step(now.toSec(), ros::WallTime::now().toSec(), parser_.pending(), queued);
    if (step.clear_pending) reply_timeouts_ += parser_.clearPending();
    for (const auto& c : step.send) {
      parser_.expect(c);
      send(copley::encodeCommand(c));
    }
  }

  protocol::ParserStats parserStats() const override { return parser_.stats(); }

  void handleSentBytes(const std::uint8_t* data, std::size_t n) override {
    // Commands recorded on the way out, so the recorded replies pair as they did live.
    for (std::size_t i = 0; i < n; ++i) {
      const char ch = static_cast<char>(data[i]);
      if (ch == '\r' || ch == '\n') {
        if (const auto c = copley::CopleyParser::parseCommand(sent_line_)) {
          parser_.expect(*c);
        }
        sent_line_.clear();
      } else if (sent_line_.size() < 64) {
        sent_line_.push_back(ch);
      }
    }
  }

  void addDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.add("drive error replies", drive_errors_);
    stat.add("reply timeouts", reply_timeouts_);
    stat.add("latched faults", state_.latched_faults);
  }

 private:
  void commandCb(const endurance_msgs::SpoolerCommand::ConstPtr& msg) {
    std::deque<copley::Command> c;
    const double rate = msg->max_rate > 0 ? msg->max_rate : default_rate_;
    const double accel = msg->max_accel > 0 ? msg->max_accel : default_accel_;
    auto counts = [this](double meters) {
      return static_cast<std::int64_t>(std::llround(sign_ * meters * counts_per_meter_));
    };
    auto tenthCountsPerSecond = [this](double mps) {
      return static_cast<std::int64_t>(std::llround(std::fabs(mps) * counts_per_meter_ * 10.0));
    };
    switch (msg->command) {
      case endurance_msgs::SpoolerCommand::STOP:
        c.push_back(copley::trajectoryCommand(0, node_));
        c.push_back(copley::setCommand(copley::kRegProgrammedVelocity, 0, node_));
        break;
      case endurance_msgs::SpoolerCommand::VELOCITY: {
        const double v = std::max(-rate, std::min(rate, msg->payout_rate));
        c.push_back(copley::setCommand(copley::kRegDesiredState, copley::kStateVelocity, node_));
        c.push_back(copley::setCommand(
            copley::kRegProgrammedVelocity,
            static_cast<std::int64_t>(std::llround(sign_ * v * counts_per_meter_ * 10.0)), node_));
        mode_ = endurance_msgs::SpoolerState::MODE_VELOCITY;
        break;
      }
      case endurance_msgs::SpoolerCommand::POSITION: {
        if (!(msg->payout >= 0.0 && msg->payout <= max_payout_)) {
          NODELET_ERROR("%s: POSITION payout %.3f m outside [0, %.3f] (~max_payout); ignored",
                        device_name_.c_str(), msg->payout, max_payout_);
          return;
        }
        const std::int64_t acc =
            std::max<std::int64_t>(1, std::llround(accel * counts_per_meter_ / 10.0));
        c.push_back(copley::setCommand(copley::kRegDesiredState, copley::kStatePosition, node_));
        c.push_back(copley::setCommand(copley::kRegProfileType, 0, node_));
        c.push_back(copley::setCommand(copley::kRegTrajectoryPosition, counts(msg->payout), node_));
        c.push_back(copley::setCommand(copley::kRegTrajectoryMaxVelocity,
                                       tenthCountsPerSecond(rate), node_));
        c.push_back(copley::setCommand(copley::kRegTrajectoryMaxAccel, acc, node_));
        c.push_back(copley::setCommand(copley::kRegTrajectoryMaxDecel, acc, node_));
        c.push_back(copley::trajectoryCommand(1, node_));
        mode_ = endurance_msgs::SpoolerState::MODE_POSITION;
        break;
      }
      case endurance_msgs::SpoolerCommand::DISABLE:
        c.push_back(copley::setCommand(copley::kRegDesiredState, copley::kStateDisabled, node_));
        mode_ = endurance_msgs::SpoolerState::MODE_DISABLED;
        break;
      case endurance_msgs::SpoolerCommand::CLEAR_FAULT:
        c.push_back(copley::setCommand(copley::kRegLatchedFaults, 0xFFFF, node_));
        break;
      default:
        NODELET_ERROR("%s: unknown spooler command %u (allowed 0..4); ignored",
                      device_name_.c_str(), msg->command);
        return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.insert(commands_.end(), c.begin(), c.end());
  }

  // `arrival`: when the position reply of this cycle arrived.
  void publishState(const ros::Time& arrival) {
    if (!state_.has_position) {
      return;
    }
    endurance_msgs::SpoolerState msg;
    msg.header.stamp = validityStamp(false, 0.0, arrival);
    msg.header.frame_id = frame_id_;
    msg.encoder_counts = state_.position_counts;
    msg.payout = sign_ * static_cast<double>(state_.position_counts) / counts_per_meter_;
    const double t = msg.header.stamp.toSec();
    msg.payout_rate = last_state_time_ > 0.0 && t > last_state_time_
                          ? (msg.payout - last_payout_) / (t - last_state_time_)
                          : 0.0;
    last_payout_ = msg.payout;
    last_state_time_ = t;
    msg.motor_current = state_.current;
    msg.following_error = std::numeric_limits<double>::quiet_NaN();  // not polled
    msg.fault_register = state_.latched_faults;
    msg.mode = state_.latched_faults != 0
                   ? static_cast<std::uint8_t>(endurance_msgs::SpoolerState::MODE_FAULT)
                   : mode_.load();
    msg.stowed = std::fabs(msg.payout) <= stow_tolerance_;
    state_pub_.publish(msg);
  }

  copley::CopleyParser parser_;
  copley::DriveState state_;
  ros::Time position_arrival_;  // arrival of the latest position reply
  std::string sent_line_;       // reparse mode: partial recorded command line
  std::mutex mutex_;
  std::deque<copley::Command> commands_;
  ros::Publisher state_pub_;
  ros::Subscriber command_sub_;
  std::atomic<std::uint8_t> mode_{endurance_msgs::SpoolerState::MODE_IDLE};  // set by commandCb
  double counts_per_meter_ = 1e5;                                            // [counts/m] of cable
  double sign_ = 1.0;
  double default_rate_ = 0.2;     // [m/s]
  double default_accel_ = 0.1;    // [m/s^2]
  double max_payout_ = 40.0;      // [m]
  double stow_tolerance_ = 0.02;  // [m]
  int node_ = -1;
  std::unique_ptr<CopleyScheduler> scheduler_;  // polls, commands and reply timeouts
  double last_payout_ = 0.0;                    // [m]
  double last_state_time_ = 0.0;                // [s]
  std::uint64_t drive_errors_ = 0;
  std::uint64_t reply_timeouts_ = 0;
};

/// The nodelet class (nodelet_plugins.xml: endurance_driver/spooler).
using SpoolerNodelet = DriverPlugin<SpoolerDevice>;

}  // namespace endurance_driver

PLUGINLIB_EXPORT_CLASS(endurance_driver::SpoolerNodelet, nodelet::Nodelet)
