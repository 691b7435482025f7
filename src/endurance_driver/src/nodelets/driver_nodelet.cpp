#include "endurance_driver/nodelets/driver_nodelet.h"

#include "endurance_common/ros_params.h"

#include <algorithm>
#include <cmath>

#include <sstream>
#include <stdexcept>

namespace endurance_driver {

DriverNodelet::~DriverNodelet() { stopWorker(); }

void DriverNodelet::stopWorker() {
  stop_ = true;
  if (worker_.joinable()) {
    worker_.join();
  }
  raw_sub_.shutdown();
}

void DriverNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  endurance_common::ParamReader params = endurance_common::privateParams(pnh);
  using endurance_common::Range;
  std::string raw_input;
  try {
    raw_input = params.text("raw_input_topic", "");
    if (!raw_input.empty()) {
      uri_ = "file:///dev/null";  // placeholder: no device in reparse mode
      params.markRead("uri");     // a vehicle's port may still be loaded beside the reparse
    } else {
      uri_ = params.requiredText("uri", "a device address: serial://, tcp://, udp:// or file://");
    }
    transport_ = transport::makeTransport(uri_);
    // Default: the nodelet's base name ("/vehicle/dvl" -> "dvl").
    const std::string& full = getName();
    device_name_ = params.text("device_name", full.substr(full.rfind('/') + 1));
    if (device_name_.empty() || device_name_.find('/') != std::string::npos) {
      throw endurance_common::ParamError(
          "~device_name",
          "~device_name = '" + device_name_ + "' must be a non-empty name without '/'");
    }
    frame_id_ = params.frame("frame_id", defaultFrameId());
    latency_ = params.number("latency", 0.0, 0.0, 10.0, "s");
    use_instrument_time_ = params.flag("use_instrument_time", false);
    const double window = params.number("clock_window", 10.0, 0.1, 3600.0, "s");
    const double jump = params.number("clock_reset_threshold", 1.0, 1e-3, 1e6, "s");
    clock_ = std::make_unique<ClockMapper>(window, jump);
    const double rate =
        params.number("expected_rate", defaultExpectedRate(), Range::closed(1e-3, 1e4), "Hz");
    max_age_ = params.number("max_age", 3.0 / rate, 1e-3, 3600.0, "s");
    read_timeout_ = params.number("read_timeout", 0.02, 1e-3, 1.0, "s");
    rejection_watch_ = RejectionWatch(
        params.number("reject_alarm", std::max(5.0, 3.0 / rate), 0.1, 3600.0, "s"));
    min_rate_ = rate * 0.8;
    max_rate_ = rate * 1.2;
    configure(nh, params);
  } catch (const std::exception& e) {
    endurance_common::failStartup(getName(),
                                  device_name_.empty() ? uri_ : device_name_ + " " + uri_, e);
  }
  endurance_common::warnUnread(params, getName());
  updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
  updater_->setHardwareID(device_name_ + " " + uri_);
  freq_ = std::make_unique<diagnostic_updater::FrequencyStatus>(
      diagnostic_updater::FrequencyStatusParam(&min_rate_, &max_rate_, 0.0, 10),
      device_name_ + " frame rate");
  updater_->add(*freq_);
  updater_->add(device_name_ + " link", this, &DriverNodelet::diagnose);
  if (!raw_input.empty()) {
    // Reparse mode: the bytes come from a recording; nothing is re-published raw.
    uri_ = "raw topic " + raw_input;
    connected_ = true;
    raw_sub_ = nh.subscribe(raw_input, 1000, &DriverNodelet::rawInputCb, this);
    return;
  }
  raw_pub_ = nh.advertise<endurance_msgs::RawData>("raw/" + device_name_, 100);
  worker_ = std::thread(&DriverNodelet::run, this);
}

void DriverNodelet::rawInputCb(const endurance_msgs::RawData::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(parse_mutex_);
  if (msg->direction == endurance_msgs::RawData::DIRECTION_OUT) {
    handleSentBytes(msg->data.data(), msg->data.size());
    return;
  }
  handleBytes(msg->data.data(), msg->data.size(), msg->header.stamp);
  updater_->update();
}

void DriverNodelet::send(const std::string& bytes) {
  std::lock_guard<std::mutex> lock(out_mutex_);
  out_queue_.push_back(bytes);
  while (out_queue_.size() > 256) {
    out_queue_.pop_front();  // a dead link must not grow memory without bound
  }
}

void DriverNodelet::frameDecoded(const ros::Time& arrival) {
  freq_->tick();
  last_good_ = arrival.toSec();
}

ros::Time DriverNodelet::validityStamp(bool has_instrument_time, double instrument_time,
                                       const ros::Time& arrival) {
  if (use_instrument_time_ && has_instrument_time && std::isfinite(instrument_time) && clock_) {
    // The instrument's sample time on the host clock (offset from the least-delayed arrivals).
    const double t = clock_->map(instrument_time, arrival.toSec() - latency_);
    if (t > 0.0) return ros::Time(t);
  }
  const double t = arrival.toSec() - latency_;
  return t > 0.0 ? ros::Time(t) : arrival;
}

void DriverNodelet::publishRaw(const std::uint8_t* data, std::size_t n, std::uint8_t direction,
                               const ros::Time& stamp) {
  endurance_msgs::RawData msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame_id_;
  msg.device = device_name_;
  msg.protocol = protocol();
  msg.direction = direction;
  msg.data.assign(data, data + n);
  raw_pub_.publish(msg);
}

void DriverNodelet::run() {
  std::vector<std::uint8_t> buf(4096);
  bool was_connected = false;
  bool open_called = false;
  ros::WallTime next_open;
  const auto timeout = std::chrono::milliseconds(static_cast<int>(read_timeout_ * 1000.0));
  while (!stop_ && ros::ok()) {
    if (!open_called || (!transport_->isOpen() && ros::WallTime::now() >= next_open &&
                         uri_.rfind("tcp://", 0) != 0)) {
      open_called = true;
      try {
        transport_->open();
      } catch (const std::exception& e) {
        NODELET_WARN_THROTTLE(10.0, "%s: %s (retrying)", device_name_.c_str(), e.what());
        next_open = ros::WallTime::now() + ros::WallDuration(1.0);
      }
    }
    const auto r = transport_->read(buf.data(), buf.size(), timeout);
    const ros::Time now = ros::Time::now();
    connected_ = transport_->isOpen();
    if (connected_ && !was_connected) {
      NODELET_INFO("%s: connected to %s", device_name_.c_str(), uri_.c_str());
      onConnected();
    } else if (!connected_ && was_connected) {
      NODELET_WARN("%s: lost %s", device_name_.c_str(), uri_.c_str());
    }
    was_connected = connected_;
    if (r.status == transport::Transport::Status::kData) {
      publishRaw(buf.data(), r.bytes, endurance_msgs::RawData::DIRECTION_IN, now);
      handleBytes(buf.data(), r.bytes, now);
    } else if (r.status == transport::Transport::Status::kEndOfFile) {
      NODELET_INFO_ONCE("%s: end of replay %s", device_name_.c_str(), uri_.c_str());
      ros::WallDuration(read_timeout_).sleep();
    } else if (r.status == transport::Transport::Status::kDisconnected && !connected_) {
      ros::WallDuration(read_timeout_).sleep();
    }
    onIdle(now);
    std::deque<std::string> out;
    {
      std::lock_guard<std::mutex> lock(out_mutex_);
      out.swap(out_queue_);
    }
    for (const std::string& s : out) {
      const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
      if (transport_->write(p, s.size())) {
        publishRaw(p, s.size(), endurance_msgs::RawData::DIRECTION_OUT, ros::Time::now());
      }
    }
    updater_->update();
  }
  transport_->close();
}

void DriverNodelet::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const protocol::ParserStats p = parserStats();
  const transport::TransportStats& t = transport_->stats();
  const double last = last_good_;
  const double now = ros::Time::now().toSec();
  const double age = last > 0.0 ? now - last : -1.0;
  // Every frame rejected: bytes arrive and frame, but none passes (a wrong address, unit or
  // output format; a recording re-parsed with another vehicle's settings). Said loudly.
  const std::uint64_t rejected = p.checksum_failures + p.truncated + p.malformed;
  rejection_watch_.update(p.frames_ok, rejected, now);
  const bool rejecting = rejection_watch_.rejecting();
  if (rejecting) {
    NODELET_ERROR_THROTTLE(30.0,
                           "%s: every frame rejected for %.0f s (%llu since the last good one: "
                           "checksum %llu, truncated %llu, malformed %llu of %llu in all; %llu "
                           "good): the device's settings (address, unit, output format, baud "
                           "rate) do not match what it sends",
                           device_name_.c_str(), rejection_watch_.rejectingFor(),
                           static_cast<unsigned long long>(rejection_watch_.rejectedSinceGood()),
                           static_cast<unsigned long long>(p.checksum_failures),
                           static_cast<unsigned long long>(p.truncated),
                           static_cast<unsigned long long>(p.malformed),
                           static_cast<unsigned long long>(rejected),
                           static_cast<unsigned long long>(p.frames_ok));
  }
  if (!connected_) {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "not connected to %s", uri_.c_str());
  } else if (rejecting) {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR,
                  "every frame rejected for %.0f s (%llu): check the device settings "
                  "(address, unit, output format)",
                  rejection_watch_.rejectingFor(),
                  static_cast<unsigned long long>(rejection_watch_.rejectedSinceGood()));
  } else if (last <= 0.0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "connected, no good frame yet");
  } else if (age > max_age_) {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "last good frame %.1f s ago", age);
  } else {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "receiving");
  }
  stat.add("uri", uri_);
  stat.add("protocol", protocol());
  stat.add("last good frame age [s]", age);
  stat.add("frames parsed", p.frames_ok);
  if (use_instrument_time_ && clock_ && clock_->valid()) {
    stat.add("instrument clock offset [s]", clock_->offset());
    stat.add("instrument clock jumps", clock_->resets());
  }
  stat.add("checksum failures", p.checksum_failures);
  stat.add("resyncs", p.resyncs);
  stat.add("bytes discarded", p.bytes_discarded);
  stat.add("truncated frames", p.truncated);
  stat.add("malformed frames", p.malformed);
  stat.add("bytes in", t.bytes_in);
  stat.add("bytes out", t.bytes_out);
  stat.add("reconnects", t.reconnects);
  stat.add("disconnects", t.disconnects);
  stat.add("open failures", t.open_failures);
  addDiagnostics(stat);
}

}  // namespace endurance_driver
