// Sonde altimeter (Tritech PA500-style) -> sensor_msgs/Range on sonde/altimeter; a no-return
// sample is published as +inf (REP-117).
#include <sensor_msgs/Range.h>
#include <pluginlib/class_list_macros.hpp>

#include <limits>

#include "endurance_driver/nodelets/driver_nodelet.h"
#include "endurance_driver/protocol/pa500.h"

namespace endurance_driver {

class AltimeterDevice : public DriverNodelet {
 protected:
  std::string protocol() const override { return "pa500"; }
  std::string defaultFrameId() const override { return "sonde_link"; }
  double defaultExpectedRate() const override { return 10.0; }

  void configure(ros::NodeHandle& nh, endurance_common::ParamReader& params) override {
    min_range_ = params.number("min_range", 0.1, 0.0, 100.0, "m");
    max_range_ = params.number("max_range", 50.0, min_range_ + 1e-3, 999.999, "m");
    fov_ = params.number("field_of_view", 0.105, 0.0, M_PI, "rad");  // [rad] PA500: 6 deg conical
    parser_ = std::make_unique<protocol::pa500::Pa500Parser>(min_range_, max_range_);
    pub_ = nh.advertise<sensor_msgs::Range>("sonde/altimeter", 20);
  }

  void handleBytes(const std::uint8_t* data, std::size_t n, const ros::Time& arrival) override {
    std::vector<protocol::pa500::RangeSample> out;
    parser_->feed(data, n, out);
    for (const auto& s : out) {
      sensor_msgs::Range msg;
      msg.header.stamp = validityStamp(false, 0.0, arrival);
      msg.header.frame_id = frame_id_;
      msg.radiation_type = sensor_msgs::Range::ULTRASOUND;
      msg.field_of_view = static_cast<float>(fov_);
      msg.min_range = static_cast<float>(min_range_);
      msg.max_range = static_cast<float>(max_range_);
      msg.range = s.valid ? static_cast<float>(s.range) : std::numeric_limits<float>::infinity();
      pub_.publish(msg);
      frameDecoded(arrival);
    }
  }

  protocol::ParserStats parserStats() const override {
    return parser_ ? parser_->stats() : protocol::ParserStats{};
  }

  void addDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.add("no-return samples", parser_ ? parser_->noReturns() : 0);
  }

 private:
  std::unique_ptr<protocol::pa500::Pa500Parser> parser_;
  ros::Publisher pub_;
  double min_range_ = 0.1;   // [m]
  double max_range_ = 50.0;  // [m]
  double fov_ = 0.105;       // [rad]
};

/// The nodelet class (nodelet_plugins.xml: endurance_driver/altimeter).
using AltimeterNodelet = DriverPlugin<AltimeterDevice>;

}  // namespace endurance_driver

PLUGINLIB_EXPORT_CLASS(endurance_driver::AltimeterNodelet, nodelet::Nodelet)
