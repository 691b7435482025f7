// USBL (Kongsberg $PSIMSSB) -> endurance_msgs/UsblFix on usbl/fix, position in usbl_link (FLU)
// for Cartesian heading-up sentences. Covariance from the horizontal error model
// sigma = a + b * range (seed paper: 0.9 m + 0.019 x range) and a large vertical sigma.
#include <endurance_msgs/UsblFix.h>
#include <pluginlib/class_list_macros.hpp>

#include <cmath>
#include <limits>

#include "endurance_driver/conversions.h"
#include "endurance_driver/nodelets/driver_nodelet.h"
#include "endurance_driver/protocol/psimssb.h"

namespace endurance_driver {

class UsblDevice : public DriverNodelet {
 protected:
  std::string protocol() const override { return "psimssb"; }
  std::string defaultFrameId() const override { return "usbl_link"; }
  double defaultExpectedRate() const override { return 0.3; }

  void configure(ros::NodeHandle& nh, endurance_common::ParamReader& params) override {
    sigma_a_ = params.number("horizontal_sigma_base", 0.9, 0.0, 100.0, "m");
    sigma_b_ = params.number("horizontal_sigma_per_range", 0.019, 0.0, 1.0, "m/m");
    sigma_z_ = params.number("vertical_sigma", 10.0, 0.0, 1000.0, "m");
    pub_ = nh.advertise<endurance_msgs::UsblFix>("usbl/fix", 10);
  }

  void handleBytes(const std::uint8_t* data, std::size_t n, const ros::Time& arrival) override {
    std::vector<protocol::psimssb::UsblFix> out;
    parser_.feed(data, n, out);
    for (const auto& f : out) {
      publish(f, arrival);
      frameDecoded(arrival);
    }
  }

  protocol::ParserStats parserStats() const override { return parser_.stats(); }

 private:
  void publish(const protocol::psimssb::UsblFix& f, const ros::Time& arrival) {
    bool unsupported_frame = false;
    endurance_msgs::UsblFix msg =
        conversions::toUsblFix(f, frame_id_, {sigma_a_, sigma_b_, sigma_z_}, &unsupported_frame);
    bool has_time = false;
    double t = 0.0;
    if (f.has_time) {
      t = protocol::psimssb::resolveTimeOfDay(f.utc_time_of_day, arrival.toSec());
      has_time = t > 0.0;
      msg.instrument_time = has_time ? ros::Time(t) : ros::Time();
    }
    msg.header.stamp = validityStamp(has_time, t, arrival);
    msg.arrival_time = arrival;
    if (unsupported_frame) {
      NODELET_WARN_ONCE(
          "%s: $PSIMSSB in coordinate system %c / orientation %c is not "
          "converted to %s; configure Cartesian heading-up output",
          device_name_.c_str(), f.coord_system, f.orientation, frame_id_.c_str());
    }
    pub_.publish(msg);
  }

  protocol::psimssb::PsimssbParser parser_;
  ros::Publisher pub_;
  double sigma_a_ = 0.9;    // [m]
  double sigma_b_ = 0.019;  // [m/m]
  double sigma_z_ = 10.0;   // [m]
};

/// The nodelet class (nodelet_plugins.xml: endurance_driver/usbl).
using UsblNodelet = DriverPlugin<UsblDevice>;

}  // namespace endurance_driver

PLUGINLIB_EXPORT_CLASS(endurance_driver::UsblNodelet, nodelet::Nodelet)
