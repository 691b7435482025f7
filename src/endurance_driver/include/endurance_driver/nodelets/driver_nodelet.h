// Common skeleton of every device nodelet: a transport chosen by the `uri` parameter, a worker
// thread (atomic stop flag; joined by DriverPlugin's destructor before the device's own members
// go, so no device class has to remember it) that reads bytes, publishes them raw
// (endurance_msgs/RawData) and hands them to the protocol parser of the derived class, an
// outgoing queue written by the same thread, and diagnostic_updater status (rate against the
// expected rate, age of the last good frame, parser and transport counters).
//
// Parameters (private):
//   uri             (string, required)  device address, see transport.h
//   device_name     (string, nodelet name)  used in RawData.device and diagnostics
//   frame_id        (string, per device)    header.frame_id of the parsed output
//   latency         (double, 0 [s], >= 0)   stamp = arrival time - latency (no instrument time)
//   use_instrument_time (bool, false)       stamp with the instrument's own sample time, mapped
//                                           onto the host clock (ClockMapper), when it has one
//   clock_window    (double, 10 [s], 0.1..3600)  window of the instrument clock offset estimate
//   clock_reset_threshold (double, 1 [s])   offset change taken as an instrument clock jump
//   expected_rate   (double, per device [Hz], > 0)  for the frequency diagnostic
//   max_age         (double, 3/expected_rate [s])   last good frame older -> ERROR
//   read_timeout    (double, 0.02 [s])      worker poll period
//   reject_alarm    (double, max(5, 3/expected_rate) [s])  frames arriving but every one
//                                           rejected (3 or more) this long -> ERROR diagnostic
//                                           and an error log naming the likely cause
//   raw_input_topic (string, "")            reparse mode: no device; parse the device->host
//                                           RawData of this topic (e.g. from rosbag play)
//                                           instead, stamped with the RawData stamps
//
// Every parameter is read through endurance_common::ParamReader: a value outside its range
// stops the start (FATAL log, ERROR diagnostic, the loader process exits non-zero), and a key in
// the nodelet's namespace that nobody read is warned about.
//
// Adding a device: derive `class FooDevice : public DriverNodelet`, implement the hooks below,
// and export `DriverPlugin<FooDevice>` (see ahrs_nodelet.cpp).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/update_functions.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <endurance_msgs/RawData.h>

#include "endurance_common/params.h"

#include "endurance_driver/clock_mapper.h"
#include "endurance_driver/protocol/parser_stats.h"
#include "endurance_driver/rejection_watch.h"
#include "endurance_driver/transport/transport.h"

namespace endurance_driver {

class DriverNodelet : public nodelet::Nodelet {
 public:
  ~DriverNodelet() override;

 protected:
  /// Protocol name as in RawData.protocol.
  virtual std::string protocol() const = 0;
  /// Default values of the per-device parameters.
  virtual std::string defaultFrameId() const = 0;
  virtual double defaultExpectedRate() const = 0;
  /// Reads the device's parameters from `params` (the nodelet's private namespace) and
  /// advertises topics. Throws (ParamError from the reader, or std::invalid_argument) with a
  /// message naming the parameter and its allowed range.
  virtual void configure(ros::NodeHandle& nh, endurance_common::ParamReader& params) = 0;
  /// Called from the worker thread with bytes just read.
  virtual void handleBytes(const std::uint8_t* data, std::size_t n, const ros::Time& arrival) = 0;
  virtual protocol::ParserStats parserStats() const = 0;
  /// Reparse mode only: host->device bytes found in the recording (e.g. to pair replies).
  virtual void handleSentBytes(const std::uint8_t* /*data*/, std::size_t /*n*/) {}
  /// Called from the worker thread after each (re)connection, e.g. to start the output.
  virtual void onConnected() {}
  /// Called from the worker thread every loop (about read_timeout), e.g. to poll a drive.
  virtual void onIdle(const ros::Time& /*now*/) {}
  /// Extra diagnostics of the device.
  virtual void addDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& /*stat*/) {}

  /// Stops and joins the worker and the reparse subscription. DriverPlugin calls it before the
  /// device object is destroyed, so the worker never runs a hook of a destroyed device.
  void stopWorker();
  /// Queues bytes for the device (thread-safe); they are written and published as RawData out.
  void send(const std::string& bytes);
  /// A good frame was decoded (for rate and age diagnostics).
  void frameDecoded(const ros::Time& arrival);
  /// Time of validity: the instrument time mapped onto the host clock when enabled and
  /// available, else arrival - latency. Called from the parsing thread only.
  ros::Time validityStamp(bool has_instrument_time, double instrument_time,
                          const ros::Time& arrival);

  std::string device_name_;
  std::string frame_id_;
  double latency_ = 0.0;  // [s]
  bool use_instrument_time_ = false;
  std::unique_ptr<ClockMapper> clock_;

 private:
  void onInit() final;
  void run();
  void rawInputCb(const endurance_msgs::RawData::ConstPtr& msg);
  void publishRaw(const std::uint8_t* data, std::size_t n, std::uint8_t direction,
                  const ros::Time& stamp);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  std::unique_ptr<transport::Transport> transport_;
  std::thread worker_;
  std::atomic<bool> stop_{false};
  std::mutex out_mutex_;
  std::deque<std::string> out_queue_;
  ros::Publisher raw_pub_;
  ros::Subscriber raw_sub_;
  std::mutex parse_mutex_;  // reparse mode: callbacks may run on several threads
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  std::unique_ptr<diagnostic_updater::FrequencyStatus> freq_;
  double min_rate_ = 0.0;       // [Hz]
  double max_rate_ = 0.0;       // [Hz]
  double max_age_ = 1.0;        // [s]
  double read_timeout_ = 0.02;  // [s]
  RejectionWatch rejection_watch_;  // diagnose() only
  std::string uri_;
  std::atomic<double> last_good_{0.0};  // [s] arrival time of the last good frame
  std::atomic<bool> connected_{false};
};

/// The nodelet class of a device: stops the worker first thing in its destruction, while the
/// device's members the worker's hooks use still exist.
template <class Device>
class DriverPlugin final : public Device {
 public:
  ~DriverPlugin() override { this->stopWorker(); }
};

}  // namespace endurance_driver
