// Depth sensor (Paroscientific Digiquartz) -> sensor_msgs/FluidPressure on <topic_ns>/pressure
// and geometry_msgs/PoseWithCovarianceStamped on <topic_ns>/depth (z = -depth of the sensor,
// only z is measured: the other variances are huge). One nodelet per sensor.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <sensor_msgs/FluidPressure.h>
#include <pluginlib/class_list_macros.hpp>

#include <stdexcept>

#include "endurance_driver/conversions.h"
#include "endurance_driver/nodelets/driver_nodelet.h"
#include "endurance_driver/protocol/paroscientific.h"

namespace endurance_driver {

class DepthDevice : public DriverNodelet {
 protected:
  std::string protocol() const override { return "paro"; }
  std::string defaultFrameId() const override { return "depth_fwd_link"; }
  double defaultExpectedRate() const override { return 10.0; }

  void configure(ros::NodeHandle& nh, endurance_common::ParamReader& params) override {
    const std::string unit_name = params.text("unit", "psi");
    const auto unit = protocol::paro::unitFromName(unit_name);
    if (!unit) {
      throw std::invalid_argument(
          "parameter ~unit = '" + unit_name +
          "' (allowed: psi, hPa, mbar, bar, kPa, MPa, inHg, mmHg, mH2O, Pa)");
    }
    address_ = static_cast<int>(params.integer("address", 1, 1, 98));
    parser_ = std::make_unique<protocol::paro::ParoParser>(*unit, address_);
    atmospheric_ = params.number("atmospheric_pressure", 101325.0, 50000.0, 120000.0, "Pa");
    density_ = params.number("water_density", 1000.0, 900.0, 1100.0, "kg/m^3");
    gravity_ = params.number("gravity", 9.81, 9.7, 9.9, "m/s^2");
    const double sigma_p = params.number("pressure_stddev", 60.0, 0.0, 1e5, "Pa");  // [Pa] ~6 mm
    pressure_var_ = sigma_p * sigma_p;
    world_frame_ = params.frame("world_frame", "map");
    start_continuous_ = params.flag("start_continuous", true);
    const std::string ns = params.text("topic_ns", "depth");
    pressure_pub_ = nh.advertise<sensor_msgs::FluidPressure>(ns + "/pressure", 20);
    depth_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>(ns + "/depth", 20);
  }

  void onConnected() override {
    if (start_continuous_) {
      send(protocol::paro::encodeCommand(address_, "P4"));  // continuous pressure
    }
  }

  void handleBytes(const std::uint8_t* data, std::size_t n, const ros::Time& arrival) override {
    std::vector<protocol::paro::PressureSample> out;
    parser_->feed(data, n, out);
    for (const auto& s : out) {
      sensor_msgs::FluidPressure p = conversions::toFluidPressure(s, frame_id_, pressure_var_);
      p.header.stamp = validityStamp(false, 0.0, arrival);
      pressure_pub_.publish(p);
      geometry_msgs::PoseWithCovarianceStamped d;
      d.header.stamp = p.header.stamp;
      d.header.frame_id = world_frame_;
      const double depth = (s.pressure - atmospheric_) / (density_ * gravity_);  // [m] down
      d.pose.pose.position.z = -depth;
      d.pose.pose.orientation.w = 1.0;
      for (int i = 0; i < 36; i += 7) {
        d.pose.covariance[i] = 1e6;
      }
      d.pose.covariance[14] = pressure_var_ / std::pow(density_ * gravity_, 2);
      depth_pub_.publish(d);
      frameDecoded(arrival);
    }
  }

  protocol::ParserStats parserStats() const override {
    return parser_ ? parser_->stats() : protocol::ParserStats{};
  }

 private:
  std::unique_ptr<protocol::paro::ParoParser> parser_;
  ros::Publisher pressure_pub_;
  ros::Publisher depth_pub_;
  int address_ = 1;
  double atmospheric_ = 101325.0;  // [Pa] at the water line
  double density_ = 1000.0;        // [kg/m^3]
  double gravity_ = 9.81;          // [m/s^2]
  double pressure_var_ = 3600.0;   // [Pa^2]
  std::string world_frame_;
  bool start_continuous_ = true;
};

/// The nodelet class (nodelet_plugins.xml: endurance_driver/depth).
using DepthNodelet = DriverPlugin<DepthDevice>;

}  // namespace endurance_driver

PLUGINLIB_EXPORT_CLASS(endurance_driver::DepthNodelet, nodelet::Nodelet)
