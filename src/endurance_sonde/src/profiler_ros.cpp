#include "endurance_sonde/profiler_ros.h"

#include "endurance_common/ros_params.h"

#include <endurance_msgs/BinnedProfile.h>
#include <endurance_msgs/SpoolerCommand.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <utility>

namespace endurance_sonde {
namespace {
uint8_t outcomeToMsg(Outcome outcome) {
  using R = endurance_msgs::ProfileResult;
  switch (outcome) {
    case Outcome::SUCCEEDED:
      return R::OUTCOME_SUCCEEDED;
    case Outcome::PREEMPTED:
      return R::OUTCOME_PREEMPTED;
    case Outcome::ABORTED_STALL:
      return R::OUTCOME_ABORTED_STALL;
    case Outcome::ABORTED_CONFIDENCE:
      return R::OUTCOME_ABORTED_CONFIDENCE;
    case Outcome::ABORTED_PAYOUT_LIMIT:
      return R::OUTCOME_ABORTED_PAYOUT_LIMIT;
    case Outcome::REJECTED:
      return R::OUTCOME_REJECTED;
    case Outcome::ABORTED_FAULT:
    case Outcome::NONE:
      break;
  }
  return R::OUTCOME_ABORTED_FAULT;
}

// Keeps the winch safe on every way out of the execute callback (return, exception).
class SafeStopGuard {
 public:
  explicit SafeStopGuard(std::function<void()> stop) : stop_(std::move(stop)) {}
  ~SafeStopGuard() { stop_(); }
  SafeStopGuard(const SafeStopGuard&) = delete;
  SafeStopGuard& operator=(const SafeStopGuard&) = delete;

 private:
  std::function<void()> stop_;
};
}  // namespace

ProfilerRos::ProfilerRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
    : name_(name) {
  endurance_common::ParamReader params = endurance_common::privateParams(pnh);
  ProfilerConfig config;
  loadParameters(params, &config);  // throws naming the parameter and its range
  profiler_ = std::make_unique<Profiler>(config);
  endurance_common::warnUnread(params, name_);
  publishFixedFrames();
  command_pub_ = nh.advertise<endurance_msgs::SpoolerCommand>("spooler/command", 10);
  led_pub_ = nh.advertise<std_msgs::Bool>("sonde/led", 1, true);
  trigger_pub_ = nh.advertise<std_msgs::Header>("sonde/image_trigger", 10);
  profile_pub_ = nh.advertise<endurance_msgs::BinnedProfile>("profile/binned", 1, true);
  marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("profile/markers", 1);
  spooler_sub_ = nh.subscribe("spooler/state", 10, &ProfilerRos::spoolerCb, this);
  altimeter_sub_ = nh.subscribe("sonde/altimeter", 10, &ProfilerRos::altimeterCb, this);
  sample_sub_ = nh.subscribe("sonde/sample", 100, &ProfilerRos::sampleCb, this);
  odom_sub_ = nh.subscribe("nav/odom", 10, &ProfilerRos::odomCb, this);
  ice_pick_sub_ = nh.subscribe("mission/ice_pick", 10, &ProfilerRos::icePickCb, this);
  dvl_sub_ = nh.subscribe("dvl/data", 10, &ProfilerRos::dvlCb, this);
  manual_srv_ = nh.advertiseService("profile/manual", &ProfilerRos::manualCb, this);
  timer_ = nh.createTimer(ros::Duration(1.0 / control_rate_), &ProfilerRos::timerCb, this);
  {
    std_msgs::Bool led;
    led.data = false;
    led_pub_.publish(led);
  }
  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, name_);
  diagnostics_->setHardwareID("sonde profiler (winch, altimeter, sonde)");
  diagnostics_->add("profiler", this, &ProfilerRos::diagnose);
  diagnostics_timer_ = nh.createTimer(ros::Duration(1.0),
                                      [this](const ros::TimerEvent&) { diagnostics_->update(); });
  server_ = std::make_unique<actionlib::SimpleActionServer<endurance_msgs::ProfileAction>>(
      nh, "profile", [this](const endurance_msgs::ProfileGoalConstPtr& goal) { executeCb(goal); },
      false);
  ok_ = true;
  server_->start();  // last: every callback's state exists before the first goal
}

ProfilerRos::~ProfilerRos() {
  stopping_ = true;
  timer_.stop();
  diagnostics_timer_.stop();
  if (server_)
    server_->shutdown();  // joins the execute thread, which sees stopping_ and stops the winch
  if (ok_) {
    std::lock_guard<std::mutex> lock(mutex_);
    publishSafeStop(ros::Time::now());
  }
}

void ProfilerRos::spoolerCb(const endurance_msgs::SpoolerState::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  spooler_received_ = ros::Time::now();
  spooler_.valid = std::isfinite(msg->payout);
  spooler_.fault =
      msg->mode == endurance_msgs::SpoolerState::MODE_FAULT || msg->fault_register != 0;
  spooler_.payout = msg->payout;
  // The driver's time of validity; the profiler compares it with the reference of that moment.
  spooler_.measured = msg->header.stamp.isZero() ? std::numeric_limits<double>::quiet_NaN()
                                                 : msg->header.stamp.toSec();
  spooler_.payout_rate = msg->payout_rate;
  spooler_.motor_current = std::isfinite(msg->motor_current) ? msg->motor_current : 0.0;
  // [counts] -> [m] at the current layer.
  const double counts_per_m =
      profiler_->kinematics().countRateFromPayoutRate(1.0, std::max(0.0, msg->payout));
  spooler_.following_error =
      std::isfinite(msg->following_error) ? msg->following_error / counts_per_m : 0.0;
}

void ProfilerRos::altimeterCb(const sensor_msgs::Range::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double r = msg->range;
  const bool valid = std::isfinite(r) && r >= msg->min_range && r <= msg->max_range;
  profiler_->addAltimeter(msg->header.stamp.toSec(), r, valid);
}

void ProfilerRos::sampleCb(const endurance_msgs::SondeSample::ConstPtr& msg) {
  SondeSampleData s;
  s.stamp = msg->header.stamp.toSec();
  s.depth = msg->depth;
  s.values[CONDUCTIVITY] = msg->conductivity;
  s.values[TEMPERATURE] = msg->temperature;
  s.values[PRESSURE] = msg->pressure;
  s.values[PH] = msg->ph;
  s.values[ORP] = msg->orp;
  s.values[CHLOROPHYLL] = msg->chlorophyll;
  s.values[TURBIDITY] = msg->turbidity;
  s.values[CDOM] = msg->cdom;
  s.values[AMBIENT_LIGHT] = msg->ambient_light;
  std::lock_guard<std::mutex> lock(mutex_);
  profiler_->addSample(s);
}

void ProfilerRos::odomCb(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  odom_ = *msg;
  have_odom_ = true;
  odom_received_ = ros::Time::now();
  VehicleInput vehicle;
  vehicle.stamp = odom_received_.toSec();
  vehicle.valid = std::isfinite(msg->pose.pose.position.z);
  vehicle.depth = -msg->pose.pose.position.z;  // map is ENU with z up at the water line
  vehicle_ = vehicle;
  profiler_->updateVehicle(vehicle);
}

void ProfilerRos::icePickCb(const endurance_msgs::IcePickState::ConstPtr& msg) {
  using S = endurance_msgs::IcePickState;
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  IcePickInput in;
  // Its age counts from when the mission decided it (the header stamp), or from its arrival when
  // that is later or unset: a delayed state is as stale as a missing one.
  in.stamp =
      (msg->header.stamp.isZero() || msg->header.stamp > now ? now : msg->header.stamp).toSec();
  in.valid = true;
  in.settled = msg->state == S::SETTLED;
  in.state = msg->state_name;
  if (in.state.empty()) {
    static const char* const kNames[] = {"IDLE", "RISING", "CONTACT", "SETTLED", "FAILED"};
    in.state = msg->state <= S::FAILED ? kNames[msg->state]
                                       : "state " + std::to_string(msg->state) + " (unknown)";
  }
  in.reason = msg->reason;
  ice_pick_ = in;
  profiler_->updateIcePick(in);
}

void ProfilerRos::dvlCb(const endurance_msgs::Dvl::ConstPtr& msg) {
  if (!std::isfinite(msg->altitude) || msg->altitude <= 0.0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  have_dvl_ = true;
  dvl_received_ = ros::Time::now();
  dvl_altitude_ = msg->altitude;
}

void ProfilerRos::setPriorLocked(const ros::Time& now) {
  if (known_bottom_depth_ > 0.0) {
    profiler_->setBottomPrior(now.toSec(), known_bottom_depth_, known_bottom_sigma_,
                              BottomSource::KNOWN_DEPTH);
  } else if (have_dvl_ && have_odom_ && (now - dvl_received_).toSec() <= dvl_timeout_) {
    const double vehicle_depth = -odom_.pose.pose.position.z;
    profiler_->setBottomPrior(now.toSec(), vehicle_depth + dvl_depth_offset_ + dvl_altitude_,
                              prior_sigma_, BottomSource::DVL_ALTITUDE);
  }
}

SpoolCommandOut ProfilerRos::stepLocked(const ros::Time& now) {
  SpoolerInput s = spooler_;
  s.stamp = now.toSec();
  if (spooler_received_.isZero() || (now - spooler_received_).toSec() > spooler_timeout_) {
    s.valid = false;  // stale: the profiler stops and holds
    ROS_WARN_STREAM_THROTTLE(
        5.0, name_ << ": spooler state stale ("
                   << (spooler_received_.isZero()
                           ? std::string("never received")
                           : std::to_string((now - spooler_received_).toSec()) + " s old")
                   << ")");
  }
  const SpoolCommandOut cmd = profiler_->step(s);
  publishCommand(cmd, now);
  publishGeometry(now);
  return cmd;
}

void ProfilerRos::publishCommand(const SpoolCommandOut& cmd, const ros::Time& now, bool force) {
  // One winch command per new drive state (plus every change of mode, and a keep-alive): the
  // driver writes each command to the drive and waits for its reply before it polls the drive
  // again, so commands sent faster than the drive is read (control_rate vs its ~10 Hz poll)
  // would only delay the next spooler state; on a 9600 baud line they would also fill it.
  const bool mode_changed = !have_sent_command_ || cmd.mode != last_command_.mode;
  const bool new_state = spooler_received_ != last_command_state_;
  const bool keep_alive =
      (now - last_command_sent_).toSec() >= kCommandKeepAlive || now < last_command_sent_;
  if (force || mode_changed || new_state || keep_alive) {
    publishSpoolerCommand(cmd, now);
    have_sent_command_ = true;
    last_command_ = cmd;
    last_command_state_ = spooler_received_;
    last_command_sent_ = now;
  }
  std_msgs::Bool led;
  led.data = cmd.led_on;
  led_pub_.publish(led);
  if (cmd.capture_image) {
    std_msgs::Header trigger;
    trigger.stamp = now;
    trigger.frame_id = sonde_frame_;
    trigger_pub_.publish(trigger);
  }
}

void ProfilerRos::publishSpoolerCommand(const SpoolCommandOut& cmd, const ros::Time& now) {
  endurance_msgs::SpoolerCommand msg;
  msg.header.stamp = now;
  msg.header.frame_id = spooler_frame_;
  if (cmd.mode == SpoolCommandOut::Mode::VELOCITY) {
    msg.command = endurance_msgs::SpoolerCommand::VELOCITY;
    msg.payout_rate = cmd.payout_rate;
    // The driver clamps a VELOCITY command to max_rate (its own default when <= 0, 0.2 m/s):
    // the profiler's limit is the one that applies, or the cable lags the reference and the
    // following-error check stops the cast.
    msg.max_rate = profiler_->config().limits.max_velocity;
    msg.max_accel = profiler_->config().limits.max_acceleration;
  } else {
    msg.command = endurance_msgs::SpoolerCommand::STOP;
  }
  command_pub_.publish(msg);
}

void ProfilerRos::publishSafeStop(const ros::Time& now) {
  publishCommand(SpoolCommandOut(), now, true);
}

endurance_msgs::ProfileResult ProfilerRos::makeResult() const {
  const ProfileResult& r = profiler_->result();
  endurance_msgs::ProfileResult out;
  out.outcome = outcomeToMsg(r.outcome);
  out.message = r.message;
  out.samples = static_cast<uint32_t>(r.samples);
  out.deepest_depth = r.deepest_depth;
  out.final_height = r.final_height;
  out.images_taken = r.images_taken;
  return out;
}

void ProfilerRos::publishProfile(const ros::Time& now) {
  endurance_msgs::BinnedProfile msg;
  msg.header.stamp = now;
  msg.header.frame_id = map_frame_;
  msg.cast_number = cast_number_;
  msg.position = cast_position_;
  msg.start_time = cast_start_;
  msg.end_time = now;
  msg.bin_size = profiler_->binner().binSize();
  for (size_t k = 0; k < kInstrumentCount; ++k) msg.instrument_names.push_back(instrumentName(k));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const ProfileBin& b : profiler_->binner().bins()) {
    endurance_msgs::ProfileBin bin;
    bin.depth_top = b.depth_min;
    bin.depth_bottom = b.depth_max;
    bin.count = b.samples;
    for (size_t k = 0; k < kInstrumentCount; ++k) {
      bin.mean.push_back(b.mean[k]);
      bin.std.push_back(b.count[k] >= 2 ? b.stddev[k] : nan);
    }
    msg.bins.push_back(bin);
  }
  msg.total_samples = static_cast<uint32_t>(profiler_->binner().samples().size());
  profile_pub_.publish(msg);
}

void ProfilerRos::executeCb(const endurance_msgs::ProfileGoalConstPtr& goal) {
  try {
    executeCast(goal);
  } catch (const std::exception& e) {
    // executeCast's guard has already stopped the winch; report instead of killing the thread.
    ROS_ERROR_STREAM(name_ << ": cast aborted by an internal error: " << e.what());
    endurance_msgs::ProfileResult result;
    result.outcome = endurance_msgs::ProfileResult::OUTCOME_ABORTED_FAULT;
    result.message = std::string("internal error: ") + e.what();
    if (server_->isActive()) server_->setAborted(result, result.message);
  }
}

void ProfilerRos::executeCast(const endurance_msgs::ProfileGoalConstPtr& goal) {
  goal_running_ = true;
  SafeStopGuard guard([this] {
    std::lock_guard<std::mutex> lock(mutex_);
    if (profiler_->active()) profiler_->requestPreempt(ros::Time::now().toSec());
    publishSafeStop(ros::Time::now());
    goal_running_ = false;
  });
  ProfileGoal g;
  g.target_height = goal->target_height;
  g.max_payout = goal->max_payout;
  g.descent_speed = goal->descent_speed;
  g.ascent_speed = goal->ascent_speed;
  g.bin_size = goal->bin_size;
  g.bottom_images = goal->bottom_images;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    setPriorLocked(now);
    std::string error;
    if (!profiler_->startCast(g, now.toSec(), &error)) {
      endurance_msgs::ProfileResult result;
      result.outcome = endurance_msgs::ProfileResult::OUTCOME_REJECTED;
      result.message = error;
      ROS_WARN_STREAM(name_ << ": goal rejected: " << error);
      server_->setAborted(result, error);
      return;
    }
    ++cast_number_;
    cast_start_ = now;
    cast_position_ = odom_.pose.pose.position;
    ROS_INFO_STREAM(name_ << ": cast " << cast_number_ << " started");
  }
  ros::Rate rate(control_rate_);
  bool preempt_forwarded = false;
  while (true) {
    if (stopping_ || !ros::ok()) {
      std::lock_guard<std::mutex> lock(mutex_);
      endurance_msgs::ProfileResult result = makeResult();
      result.outcome = endurance_msgs::ProfileResult::OUTCOME_ABORTED_FAULT;
      result.message = "profiler shutting down: winch stopped with the sonde where it is";
      server_->setAborted(result, result.message);
      return;  // the guard sends the stop command
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const ros::Time now = ros::Time::now();
      if (server_->isPreemptRequested() && !preempt_forwarded) {
        profiler_->requestPreempt(now.toSec());
        preempt_forwarded = true;
      }
      stepLocked(now);
      const ProfilerFeedback f = profiler_->feedback();
      endurance_msgs::ProfileFeedback fb;
      // The phase; while the cast waits before the descent, followed by what it waits for
      // ("ICE_PICK_CHECK: waiting for the ice-pick: RISING (...)").
      fb.state = toString(f.phase);
      if (!f.waiting.empty()) fb.state += ": " + f.waiting;
      fb.sonde_depth = f.estimate.sonde_depth;
      fb.height_above_bottom = f.estimate.state == EstimatorState::LOST ||
                                       f.estimate.state == EstimatorState::UNINITIALIZED
                                   ? std::numeric_limits<double>::quiet_NaN()
                                   : f.estimate.height;
      fb.height_sigma = f.estimate.height_sigma;
      fb.estimator_state = toString(f.estimate.state);
      fb.payout = f.payout;
      fb.samples = static_cast<uint32_t>(f.samples);
      server_->publishFeedback(fb);
      if (!profiler_->active()) break;
    }
    rate.sleep();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  publishProfile(now);
  endurance_msgs::ProfileResult result = makeResult();
  result.profile = endurance_msgs::BinnedProfile();
  const Outcome outcome = profiler_->result().outcome;
  ROS_INFO_STREAM(name_ << ": cast " << cast_number_ << " ended: " << toString(outcome) << " ("
                        << result.message << "), " << result.samples << " samples");
  if (outcome == Outcome::SUCCEEDED)
    server_->setSucceeded(result, result.message);
  else if (outcome == Outcome::PREEMPTED)
    server_->setPreempted(result, result.message);
  else
    server_->setAborted(result, result.message);
}

bool ProfilerRos::manualCb(endurance_msgs::SpoolManual::Request& req,
                           endurance_msgs::SpoolManual::Response& res) {
  ManualRequest m;
  if (req.mode == endurance_msgs::SpoolManual::Request::RELATIVE)
    m.mode = ManualRequest::Mode::RELATIVE;
  else if (req.mode == endurance_msgs::SpoolManual::Request::TO_DEPTH)
    m.mode = ManualRequest::Mode::TO_DEPTH;
  else if (req.mode == endurance_msgs::SpoolManual::Request::STOW)
    m.mode = ManualRequest::Mode::STOW;
  else {
    res.success = false;
    res.message = "field 'mode' = " + std::to_string(req.mode) +
                  " invalid; allowed 0 (RELATIVE), "
                  "1 (TO_DEPTH), 2 (STOW)";
    return true;
  }
  m.distance = req.distance;
  m.depth = req.depth;
  m.speed = req.speed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string error;
    if (goal_running_)
      error = "a profile goal is running; preempt it first";
    else {
      setPriorLocked(ros::Time::now());
      profiler_->startManual(m, ros::Time::now().toSec(), &error);
    }
    if (!error.empty()) {
      res.success = false;
      res.message = error;
      res.payout = spooler_.payout;
      return true;
    }
  }
  // The move is stepped by the timer; this callback waits for it (on a multi-threaded queue).
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(manual_timeout_);
  while (!stopping_ && ros::ok() && ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!profiler_->active()) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (profiler_->active()) {
    profiler_->requestPreempt(ros::Time::now().toSec());
    publishSafeStop(ros::Time::now());
    res.success = false;
    res.message = "manual move timed out (manual_timeout): stopped";
  } else {
    res.success = profiler_->result().outcome == Outcome::SUCCEEDED;
    res.message = profiler_->result().message;
  }
  res.payout = spooler_.payout;
  return true;
}

void ProfilerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  const HeightEstimate e = profiler_->estimator().estimate(now.toSec());
  const Phase phase = profiler_->phase();
  const bool spooler_fresh =
      !spooler_received_.isZero() && (now - spooler_received_).toSec() <= spooler_timeout_;
  if (phase == Phase::FAULT_HOLD)
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                   "winch stopped with the sonde out: " + profiler_->result().message);
  else if (!spooler_fresh)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no recent spooler state");
  else if (profiler_->active() && e.state == EstimatorState::LOST)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "height estimate lost");
  else if (const std::string waiting = profiler_->feedback().waiting; !waiting.empty())
    status.summary(diagnostic_msgs::DiagnosticStatus::OK,
                   std::string(toString(phase)) + ": " + waiting);
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, toString(phase));
  status.add("phase", toString(phase));
  status.add("estimator_state", toString(e.state));
  status.add("height_above_bottom [m]", e.height);
  status.add("height_sigma [m]", e.height_sigma);
  status.add("payout [m]", spooler_.payout);
  status.add("altimeter_accepted", e.accepted_returns);
  status.add("altimeter_rejected", e.rejected_returns);
  status.add("altimeter_dropouts", e.dropouts);
  status.add("stale_measurements", e.stale_measurements);
  // The mission's ice-pick state as the profiler judges it now (stale, or a problem with the
  // vehicle depth, named).
  const VehicleCheck vehicle =
      checkVehicleOnIcePick(vehicle_, ice_pick_, now.toSec(), odom_timeout_);
  status.add("ice_pick", vehicle.message);
  status.add("ice_picked", vehicle.ok() ? "yes" : "no");
  status.add("casts", cast_number_);
  status.add("last_outcome", toString(profiler_->result().outcome));
  status.add("last_message", profiler_->result().message);
}

void ProfilerRos::timerCb(const ros::TimerEvent&) {
  if (stopping_ || goal_running_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  if (profiler_->phase() == Phase::MANUAL)
    stepLocked(now);
  else
    publishGeometry(now);
}

}  // namespace endurance_sonde
