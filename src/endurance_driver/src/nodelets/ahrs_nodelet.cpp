// AHRS (MicroStrain MIP) -> sensor_msgs/Imu on imu/data (REP-145: FLU body frame, orientation
// of the body in ENU, covariance[0] = -1 for a field the instrument did not send).
#include <sensor_msgs/Imu.h>
#include <pluginlib/class_list_macros.hpp>

#include "endurance_driver/conversions.h"
#include "endurance_driver/nodelets/driver_nodelet.h"
#include "endurance_driver/protocol/mip.h"

namespace endurance_driver {

class AhrsDevice : public DriverNodelet {
 protected:
  std::string protocol() const override { return "mip"; }
  std::string defaultFrameId() const override { return "imu_link"; }
  double defaultExpectedRate() const override { return 100.0; }

  void configure(ros::NodeHandle& nh, endurance_common::ParamReader& params) override {
    orientation_var_ = std::pow(params.number("orientation_stddev", 0.01, 0.0, 10.0, "rad"), 2);
    gyro_var_ = std::pow(params.number("gyro_stddev", 0.002, 0.0, 10.0, "rad/s"), 2);
    accel_var_ = std::pow(params.number("accel_stddev", 0.02, 0.0, 100.0, "m/s^2"), 2);
    pub_ = nh.advertise<sensor_msgs::Imu>("imu/data", 100);
  }

  void onConnected() override {
    const auto resume = protocol::mip::encodeResume();
    send(std::string(resume.begin(), resume.end()));
  }

  void handleBytes(const std::uint8_t* data, std::size_t n, const ros::Time& arrival) override {
    protocol::mip::MipParser::Output out;
    parser_.feed(data, n, out);
    for (const auto& s : out.ahrs) {
      if (!s.has_gyro && !s.has_accel && !s.has_quaternion) {
        continue;
      }
      sensor_msgs::Imu msg =
          conversions::toImu(s, frame_id_, {orientation_var_, gyro_var_, accel_var_});
      // The MIP internal timestamp counts from power-up; with ~use_instrument_time it is mapped
      // onto the host clock (a tick-counter wrap restarts the mapping).
      msg.header.stamp = validityStamp(s.has_internal_time, s.internal_time, arrival);
      pub_.publish(msg);
      frameDecoded(arrival);
    }
  }

  protocol::ParserStats parserStats() const override { return parser_.stats(); }

 private:
  protocol::mip::MipParser parser_;
  ros::Publisher pub_;
  double orientation_var_ = 0.0;  // [rad^2]
  double gyro_var_ = 0.0;         // [(rad/s)^2]
  double accel_var_ = 0.0;        // [(m/s^2)^2]
};

/// The nodelet class (nodelet_plugins.xml: endurance_driver/ahrs).
using AhrsNodelet = DriverPlugin<AhrsDevice>;

}  // namespace endurance_driver

PLUGINLIB_EXPORT_CLASS(endurance_driver::AhrsNodelet, nodelet::Nodelet)
