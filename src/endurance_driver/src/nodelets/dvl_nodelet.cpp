// DVL (Teledyne RDI PD0) -> endurance_msgs/Dvl on dvl/data and
// geometry_msgs/TwistWithCovarianceStamped on dvl/twist (vehicle velocity over the bottom in
// dvl_link, FLU). The DVL must output ship or instrument coordinates (EX command); in earth
// or beam coordinates only the per-beam data and bottom lock are published.
#include <endurance_msgs/Dvl.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <pluginlib/class_list_macros.hpp>

#include <cmath>
#include <limits>

#include "endurance_driver/conversions.h"
#include "endurance_driver/nodelets/driver_nodelet.h"
#include "endurance_driver/protocol/pd0.h"

namespace endurance_driver {

class DvlDevice : public DriverNodelet {
 protected:
  std::string protocol() const override { return "pd0"; }
  std::string defaultFrameId() const override { return "dvl_link"; }
  double defaultExpectedRate() const override { return 5.0; }

  void configure(ros::NodeHandle& nh, endurance_common::ParamReader& params) override {
    velocity_var_ = std::pow(params.number("velocity_stddev", 0.01, 1e-6, 10.0, "m/s"), 2);
    beam_angle_ = params.number("beam_angle", 30.0, 0.0, 45.0, "deg") * M_PI / 180.0;
    dvl_pub_ = nh.advertise<endurance_msgs::Dvl>("dvl/data", 20);
    twist_pub_ = nh.advertise<geometry_msgs::TwistWithCovarianceStamped>("dvl/twist", 20);
  }

  void handleBytes(const std::uint8_t* data, std::size_t n, const ros::Time& arrival) override {
    std::vector<protocol::pd0::Ensemble> out;
    parser_.feed(data, n, out);
    for (const auto& e : out) {
      publish(e, arrival);
      frameDecoded(arrival);
    }
  }

  protocol::ParserStats parserStats() const override { return parser_.stats(); }

 private:
  void publish(const protocol::pd0::Ensemble& e, const ros::Time& arrival) {
    bool unsupported_frame = false;
    endurance_msgs::Dvl msg =
        conversions::toDvl(e, frame_id_, beam_angle_, velocity_var_, &unsupported_frame);
    msg.header.stamp = validityStamp(e.variable.has_time, e.variable.time, arrival);
    msg.arrival_time = arrival;
    if (unsupported_frame) {
      NODELET_WARN_ONCE(
          "%s: DVL outputs %s coordinates; set ship coordinates (EX) to get a velocity",
          device_name_.c_str(),
          e.fixed.frame() == protocol::pd0::CoordinateFrame::kEarth ? "earth" : "beam");
    }
    dvl_pub_.publish(msg);
    if (msg.velocity_covar[0] >= 0.0) {
      twist_pub_.publish(conversions::toTwist(msg, velocity_var_));
    }
  }

  protocol::pd0::Pd0Parser parser_;
  ros::Publisher dvl_pub_;
  ros::Publisher twist_pub_;
  double velocity_var_ = 1e-4;  // [(m/s)^2]
  double beam_angle_ = 0.5;     // [rad] fallback when the ensemble does not say
};

/// The nodelet class (nodelet_plugins.xml: endurance_driver/dvl).
using DvlNodelet = DriverPlugin<DvlDevice>;

}  // namespace endurance_driver

PLUGINLIB_EXPORT_CLASS(endurance_driver::DvlNodelet, nodelet::Nodelet)
