// device_emulators: the simulated instruments. Each device serves its real protocol on
// 127.0.0.1 (TCP, or UDP for the USBL) at its real rate, computed from sim/ground_truth plus the
// error models of config/sim_sensors.yaml; the drivers of endurance_driver connect to them
// exactly as to the vehicle's ports. Faults are switched by the sim/set_fault service.
#include <endurance_driver/protocol/pa500.h>
#include <endurance_msgs/ContactState.h>
#include <endurance_msgs/SetFault.h>
#include <geometry_msgs/PointStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>
#include <tf2_eigen/tf2_eigen.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "endurance_common/ros_params.h"
#include "endurance_sim/emulators/device_models.h"
#include "endurance_sim/emulators/sample_clock.h"
#include "endurance_sim/emulators/socket_server.h"
#include "endurance_sim/emulators/specific_force.h"
#include "endurance_sim/vehicle_model.h"

namespace endurance_sim {
namespace emulators {

class DeviceEmulatorsRos {
 public:
  DeviceEmulatorsRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

  bool init() {
    try {
      // The files hold the devices' settings (config/sim_sensors.yaml); errors name the
      // resolved parameter.
      endurance_common::ParamReader params(endurance_common::paramTree(pnh_),
                                           pnh_.getNamespace() + "/");
      const std::string world_file =
          params.requiredText("world_file", "a path to the lake world YAML");
      const std::string vehicle_file =
          params.requiredText("vehicle_file", "a path to vehicle.yaml");
      const std::string sensors_file =
          params.requiredText("sensors_file", "a path to sim_sensors.yaml");
      world_ = std::make_shared<const LakeWorld>(LakeWorld::load(world_file));
      config_ = EmulatorConfig::load(sensors_file);
      config_.hull_height = VehicleModel::load(vehicle_file).hull_height;
      endurance_common::warnUnread(params, "device_emulators");
    } catch (const std::exception& e) {
      try {
        endurance_common::failStartup(ros::this_node::getName(), "device emulators", e);
      } catch (const std::exception&) {
        return false;  // logged and on /diagnostics
      }
    }
    const std::uint32_t seed = config_.seed;
    ahrs_ = std::make_unique<AhrsModel>(config_.ahrs, seed + 1);
    dvl_ = std::make_unique<DvlModel>(config_.dvl, seed + 2);
    // Up to 1 s of samples owed after a late timer (a longer pause of the sim clock drops the
    // rest).
    ahrs_clock_ = std::make_unique<SampleClock>(
        1.0 / config_.ahrs.rate, static_cast<std::size_t>(std::ceil(config_.ahrs.rate)));
    dvl_clock_ = std::make_unique<SampleClock>(
        1.0 / config_.dvl.rate, static_cast<std::size_t>(std::ceil(config_.dvl.rate)));
    usbl_ = std::make_unique<UsblModel>(config_.usbl, seed + 3);
    altimeter_ = std::make_unique<AltimeterModel>(config_.altimeter, seed + 4);
    sonde_ = std::make_unique<SondeModel>(config_.sonde, seed + 5);
    spooler_ = std::make_unique<SpoolerModel>(config_.spooler);
    spooler_server_ = std::make_unique<TcpServer>(config_.spooler.port);
    for (std::size_t i = 0; i < config_.depth.sensors.size(); ++i) {
      depth_.push_back(std::make_unique<DepthModel>(config_.depth, i, seed + 10 + i));
      depth_servers_.push_back(std::make_unique<TcpServer>(config_.depth.sensors[i].port));
    }
    ahrs_server_ = std::make_unique<TcpServer>(config_.ahrs.port);
    dvl_server_ = std::make_unique<TcpServer>(config_.dvl.port);
    altimeter_server_ = std::make_unique<TcpServer>(config_.altimeter.port);
    sonde_server_ = std::make_unique<TcpServer>(config_.sonde.port);
    if (config_.sonar.enabled) {
      sonar_ = std::make_unique<SonarModel>(config_.sonar, seed + 6);
      sonar_server_ = std::make_unique<TcpServer>(config_.sonar.port);
    }
    usbl_sender_ = std::make_unique<UdpSender>(config_.usbl.port);
    std::string error;
    if (!openAll(&error) || !usbl_sender_->open(&error)) {
      ROS_FATAL("device_emulators: cannot serve %s", error.c_str());
      return false;
    }

    truth_sub_ = nh_.subscribe("sim/ground_truth", 20, &DeviceEmulatorsRos::onTruth, this,
                               ros::TransportHints().tcpNoDelay());
    fault_srv_ = nh_.advertiseService("sim/set_fault", &DeviceEmulatorsRos::onSetFault, this);
    // Ground truth of the sonde (simulation only): pressure port in map, height of the altimeter
    // face above the floor, and its bottom contacts (max_penetration = the most slack cable).
    sonde_truth_pub_ = nh_.advertise<geometry_msgs::PointStamped>("sim/sonde_truth", 10);
    sonde_height_pub_ = nh_.advertise<sensor_msgs::Range>("sim/sonde_height", 10);
    sonde_contacts_pub_ = nh_.advertise<endurance_msgs::ContactState>("sim/sonde_contacts", 10);
    timers_.push_back(nh_.createTimer(ros::Duration(1.0 / kSondeTruthRate),
                                      [this](const ros::TimerEvent&) { publishSondeTruth(); }));
    timers_.push_back(nh_.createTimer(ros::Duration(1.0 / config_.ahrs.rate),
                                      [this](const ros::TimerEvent& e) { sendAhrs(e); }));
    timers_.push_back(nh_.createTimer(ros::Duration(1.0 / config_.dvl.rate),
                                      [this](const ros::TimerEvent& e) { sendDvl(e); }));
    timers_.push_back(nh_.createTimer(ros::Duration(1.0 / config_.depth.rate),
                                      [this](const ros::TimerEvent&) { sendDepth(); }));
    timers_.push_back(
        nh_.createTimer(ros::Duration(0.1), [this](const ros::TimerEvent&) { sendUsbl(); }));
    timers_.push_back(nh_.createTimer(ros::Duration(1.0 / config_.altimeter.rate),
                                      [this](const ros::TimerEvent&) { sendAltimeter(); }));
    timers_.push_back(nh_.createTimer(ros::Duration(1.0 / config_.sonde.rate),
                                      [this](const ros::TimerEvent&) { sendSonde(); }));
    // The winch moves on sim time: this timer keeps it going between the driver's polls, which
    // also advance it (pollAll) so that a command starts, and a reply reports the drum, at the sim
    // instant it is exchanged, whatever the real-time factor.
    timers_.push_back(nh_.createTimer(ros::Duration(kSpoolerTimerPeriod),
                                      [this](const ros::TimerEvent&) { advanceWinch(); }));
    // Connections are made and commands answered in wall time, whatever the sim's real-time
    // factor: every 5 ms, so that a polled device (the winch drive) answers within a few ms of
    // wall clock, which at 10 x real time is still well under its driver's 0.1 s poll period.
    poll_timer_ = nh_.createWallTimer(ros::WallDuration(0.005),
                                      [this](const ros::WallTimerEvent&) { pollAll(); });
    ROS_INFO(
        "device_emulators: AHRS tcp:%d DVL tcp:%d depth tcp:%d,%d USBL udp:%d altimeter "
        "tcp:%d sonde tcp:%d sonar tcp:%d on 127.0.0.1",
        config_.ahrs.port, config_.dvl.port, config_.depth.sensors[0].port,
        config_.depth.sensors.size() > 1 ? config_.depth.sensors[1].port : -1, config_.usbl.port,
        config_.altimeter.port, config_.sonde.port, sonar_ ? config_.sonar.port : -1);
    return true;
  }

 private:
  std::vector<TcpServer*> servers() {
    std::vector<TcpServer*> s = {ahrs_server_.get(), dvl_server_.get(), altimeter_server_.get(),
                                 sonde_server_.get(), spooler_server_.get()};
    for (auto& d : depth_servers_) {
      s.push_back(d.get());
    }
    if (sonar_server_) {
      s.push_back(sonar_server_.get());
    }
    return s;
  }

  bool openAll(std::string* error) {
    for (TcpServer* s : servers()) {
      if (!s->open(error)) {
        return false;
      }
    }
    return true;
  }

  // The winch model follows the sim clock (see SpoolerModel::advanceTo).
  void advanceSpooler() {
    const ros::Time now = ros::Time::now();
    if (now.isZero()) {
      return;  // no /clock yet
    }
    const double gap = spooler_->advanceTo(now.toSec());
    if (gap > 0.0) {
      ROS_WARN("device_emulators: sim time jumped %.1f s forward; the winch is not moved over it",
               gap);
    }
  }

  // The winch on the sim clock, with the sonde's weight on the cable or not.
  void advanceWinch() {
    if (have_truth_) {
      hang();
    } else {
      advanceSpooler();
    }
  }

  void pollAll() {
    advanceWinch();
    if (faults_.active(Fault::kDeviceDisconnect) && ros::Time::now() >= reconnect_time_) {
      // The outage is over: the devices come back and the drivers may reconnect.
      faults_.set("device_disconnect", false, nullptr);
      std::string error;
      if (!openAll(&error)) {
        ROS_ERROR("device_emulators: cannot reopen %s", error.c_str());
      }
    }
    for (TcpServer* s : servers()) {
      if (s == spooler_server_.get()) {
        // The servo drive answers every command line.
        std::vector<std::uint8_t> commands;
        s->poll(&commands);
        const std::string replies = spooler_->handle(commands.data(), commands.size());
        if (!replies.empty() && !disconnected()) {
          s->send(replies);
        }
      } else if (s == sonar_server_.get()) {
        serveSonar();
      } else {
        s->poll();  // commands from the drivers (Paro P4, MIP resume) are accepted and ignored
      }
    }
  }

  // The Ping360 answers each transducer command once the head has slewed, the window's echoes
  // are in and the frame is sent (SonarModel, on the sim clock); the pose is the latest truth at
  // the transmit instant.
  void serveSonar() {
    std::vector<std::uint8_t> commands;
    sonar_server_->poll(&commands);
    const ros::Time now = ros::Time::now();
    if (now.isZero()) {
      return;  // no /clock yet
    }
    std::vector<std::uint8_t> out = sonar_->handle(commands.data(), commands.size(), now.toSec());
    if (have_truth_) {
      const std::vector<std::uint8_t> pings =
          sonar_->advance(now.toSec(), truth_.state, *world_, faults_);
      out.insert(out.end(), pings.begin(), pings.end());
    }
    if (!out.empty() && !disconnected()) {
      sonar_server_->send(out.data(), out.size());
    }
  }

  void onTruth(const nav_msgs::Odometry::ConstPtr& msg) {
    Truth t;
    t.time = msg->header.stamp.toSec();
    const auto& p = msg->pose.pose;
    t.state.position = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    t.state.orientation =
        Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
            .normalized();
    const auto& v = msg->twist.twist;
    t.state.linear_velocity = Eigen::Vector3d(v.linear.x, v.linear.y, v.linear.z);
    t.state.angular_velocity = Eigen::Vector3d(v.angular.x, v.angular.y, v.angular.z);
    // Specific force in base_link: body acceleration (finite difference of the body velocity
    // plus the transport term) minus gravity.
    Eigen::Vector3d accel = Eigen::Vector3d::Zero();
    if (have_truth_ && t.time > truth_.time) {
      accel = (t.state.linear_velocity - truth_.state.linear_velocity) / (t.time - truth_.time) +
              t.state.angular_velocity.cross(t.state.linear_velocity);
    }
    t.specific_force =
        accel + t.state.orientation.inverse() * Eigen::Vector3d(0, 0, world_->gravity());
    truth_ = t;
    have_truth_ = true;
  }

  bool disconnected() const { return faults_.active(Fault::kDeviceDisconnect); }

  Truth now() const {
    Truth t = truth_;
    t.time = ros::Time::now().toSec();  // the timer's instant; the pose is the latest truth
    return t;
  }

  // The AHRS and the DVL sample on their own clocks (SampleClock): a timer that fired late (a
  // loaded machine; roscpp skips missed periods when more than one behind) sends every sample
  // owed since the last one, each stamped with its instant on the period grid, as a free-running
  // instrument does whatever its host is doing. Samples fall due while the device is
  // disconnected too; they are lost, as on the vehicle.
  void sendAhrs(const ros::TimerEvent&) {
    for (const double instant : ahrs_clock_->due(ros::Time::now().toSec())) {
      if (have_truth_ && !disconnected()) {
        ahrs_server_->send(ahrs_->encode(ahrsTruth(instant)));
      }
    }
  }
  // The accelerometers report the mean specific force over their sample interval
  // (IntervalSpecificForce), so what they report integrates to the true change of velocity.
  Truth ahrsTruth(double time) { return ahrs_force_.sample(truth_, time, world_->gravity()); }
  void sendDvl(const ros::TimerEvent&) {
    for (const double instant : dvl_clock_->due(ros::Time::now().toSec())) {
      if (have_truth_ && !disconnected()) {
        Truth t = truth_;
        t.time = instant;
        dvl_server_->send(dvl_->encode(t, *world_, faults_));
      }
    }
  }
  void sendDepth() {
    if (have_truth_ && !disconnected()) {
      for (std::size_t i = 0; i < depth_.size(); ++i) {
        depth_servers_[i]->send(depth_[i]->encode(now(), *world_));
      }
    }
  }
  // A fix is made at its time of validity and sent after the transceiver's processing delay
  // (the sentence carries the time of validity).
  void sendUsbl() {
    const Truth t = now();
    for (const std::string& sentence : usbl_->sentencesDue(t.time)) {
      usbl_sender_->send(sentence);
    }
    if (!have_truth_ || !usbl_->due(t.time)) {
      return;
    }
    endurance_driver::protocol::psimssb::UsblFix fix;
    if (usbl_->fix(t, *world_, faults_, &fix)) {
      usbl_->queue(t.time, endurance_driver::protocol::psimssb::encode(fix));
    }
  }
  // The sonde where the winch has put it now; counts its touches of the floor (a touch is a
  // bottom contact event, however long it lasts) and takes its weight off the cable meanwhile.
  SondeHang hang() {
    advanceSpooler();
    const SondeHang h =
        hangSonde(truth_.state, config_.hull_height, config_.sonde.offset_below_hull,
                  config_.altimeter.offset_below_sonde, spooler_->payout(), *world_);
    if (h.on_bottom && !sonde_on_bottom_) {
      ++sonde_bottom_contacts_;
      ROS_WARN("device_emulators: the sonde touched the lake floor (contact %u, %.2f m slack)",
               sonde_bottom_contacts_, h.slack);
    }
    sonde_on_bottom_ = h.on_bottom;
    sonde_max_slack_ = std::max(sonde_max_slack_, h.slack);
    spooler_->setCableLoaded(!h.on_bottom);
    return h;
  }
  Eigen::Vector3d sondeAt() { return hang().port; }

  // Simulation only: where the sonde really is, for tests and the bottom camera.
  void publishSondeTruth() {
    if (!have_truth_) {
      return;
    }
    const SondeHang h = hang();
    const ros::Time stamp = ros::Time::now();
    geometry_msgs::PointStamped port;
    port.header.stamp = stamp;
    port.header.frame_id = "map";
    port.point = tf2::toMsg(h.port);
    sonde_truth_pub_.publish(port);
    sensor_msgs::Range height;
    height.header.stamp = stamp;
    height.header.frame_id = "sonde_altimeter_link";
    height.radiation_type = sensor_msgs::Range::ULTRASOUND;
    height.min_range = 0.0f;
    height.max_range = 1.0e4f;
    height.range = static_cast<float>(h.height);
    sonde_height_pub_.publish(height);
    endurance_msgs::ContactState contacts;
    contacts.header.stamp = stamp;
    contacts.header.frame_id = "map";
    contacts.bottom_contacts = sonde_bottom_contacts_;
    contacts.touching_bottom = h.on_bottom;
    contacts.max_penetration = sonde_max_slack_;
    sonde_contacts_pub_.publish(contacts);
  }
  void sendAltimeter() {
    if (have_truth_ && !disconnected()) {
      altimeter_server_->send(endurance_driver::protocol::pa500::encode(
          altimeter_->range(sondeAt(), *world_, faults_)));
    }
  }
  void sendSonde() {
    if (have_truth_ && !disconnected()) {
      sonde_server_->send(sonde_->encode(now().time, sondeAt(), *world_));
    }
  }

  bool onSetFault(endurance_msgs::SetFault::Request& req, endurance_msgs::SetFault::Response& res) {
    res.success = faults_.set(req.name, req.enable, &res.message);
    if (res.success && req.name == "device_disconnect" && req.enable) {
      for (TcpServer* s : servers()) {
        s->close();
      }
      reconnect_time_ = ros::Time::now() + ros::Duration(config_.disconnect_duration);
      res.message += " for " + std::to_string(config_.disconnect_duration) + " s";
    }
    ROS_INFO("device_emulators: %s", res.message.c_str());
    return true;
  }

  static constexpr double kSpoolerTimerPeriod = 0.02;  // [s] sim, between the driver's polls
  static constexpr double kSondeTruthRate = 20.0;      // [Hz] sim
  static constexpr double kMaxSpoolerGap = 60.0;       // [s] sim; a longer gap is a clock jump

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  ros::Subscriber truth_sub_;
  ros::ServiceServer fault_srv_;
  ros::Publisher sonde_truth_pub_;
  ros::Publisher sonde_height_pub_;
  ros::Publisher sonde_contacts_pub_;
  bool sonde_on_bottom_ = false;
  std::uint32_t sonde_bottom_contacts_ = 0;
  double sonde_max_slack_ = 0.0;  // [m]
  std::vector<ros::Timer> timers_;
  ros::WallTimer poll_timer_;
  std::shared_ptr<const LakeWorld> world_;
  EmulatorConfig config_;
  FaultSet faults_;
  ros::Time reconnect_time_;
  Truth truth_;
  bool have_truth_ = false;
  IntervalSpecificForce ahrs_force_;
  std::unique_ptr<SampleClock> ahrs_clock_, dvl_clock_;
  std::unique_ptr<AhrsModel> ahrs_;
  std::unique_ptr<DvlModel> dvl_;
  std::unique_ptr<UsblModel> usbl_;
  std::unique_ptr<AltimeterModel> altimeter_;
  std::unique_ptr<SondeModel> sonde_;
  std::unique_ptr<SpoolerModel> spooler_;
  std::unique_ptr<TcpServer> spooler_server_;
  std::unique_ptr<SonarModel> sonar_;  // when sim_sensors.yaml has a `sonar` section
  std::unique_ptr<TcpServer> sonar_server_;
  std::vector<std::unique_ptr<DepthModel>> depth_;
  std::unique_ptr<TcpServer> ahrs_server_, dvl_server_, altimeter_server_, sonde_server_;
  std::vector<std::unique_ptr<TcpServer>> depth_servers_;
  std::unique_ptr<UdpSender> usbl_sender_;
};

}  // namespace emulators
}  // namespace endurance_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "device_emulators");
  endurance_sim::emulators::DeviceEmulatorsRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.init()) {
    return 1;
  }
  ros::spin();
  return 0;
}
