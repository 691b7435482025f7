// AHRS (MicroStrain MIP) -> sensor_msgs/Imu on imu/data (REP-145: FLU body frame, orientation
// of the body in ENU, covariance[0] = -1 for a field the instrument did not send).
#include <sensor_msgs/Imu.h>
#include <pluginlib/class_list_macros.hpp>

#include "endurance_driver/nodelets/driver_nodelet.h"
#include "endurance_driver/protocol/mip.h"

namespace endurance_driver {

class AhrsNodelet : public DriverNodelet {
 public:
  ~AhrsNodelet() override { stopWorker(); }

 protected:
  std::string protocol() const override { return "mip"; }
  std::string defaultFrameId() const override { return "imu_link"; }
  double defaultExpectedRate() const override { return 100.0; }

  void configure(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    orientation_var_ = std::pow(checkedParam(pnh, "orientation_stddev", 0.01, 0.0, 10.0), 2);
    gyro_var_ = std::pow(checkedParam(pnh, "gyro_stddev", 0.002, 0.0, 10.0), 2);
    accel_var_ = std::pow(checkedParam(pnh, "accel_stddev", 0.02, 0.0, 100.0), 2);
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
      sensor_msgs::Imu msg;
      // The MIP internal timestamp counts from power-up; with ~use_instrument_time it is mapped
      // onto the host clock (a tick-counter wrap restarts the mapping).
      msg.header.stamp = validityStamp(s.has_internal_time, s.internal_time, arrival);
      msg.header.frame_id = frame_id_;
      const protocol::mip::Rep145 r = protocol::mip::toRep145(s);
      if (s.has_quaternion) {
        const auto& q = r.q_enu_flu;
        msg.orientation.w = q[0];
        msg.orientation.x = q[1];
        msg.orientation.y = q[2];
        msg.orientation.z = q[3];
        for (int i : {0, 4, 8}) {
          msg.orientation_covariance[i] = orientation_var_;
        }
      } else {
        msg.orientation_covariance[0] = -1.0;
      }
      if (s.has_gyro) {
        msg.angular_velocity.x = r.gyro[0];
        msg.angular_velocity.y = r.gyro[1];
        msg.angular_velocity.z = r.gyro[2];
        for (int i : {0, 4, 8}) {
          msg.angular_velocity_covariance[i] = gyro_var_;
        }
      } else {
        msg.angular_velocity_covariance[0] = -1.0;
      }
      if (s.has_accel) {
        msg.linear_acceleration.x = r.accel[0];
        msg.linear_acceleration.y = r.accel[1];
        msg.linear_acceleration.z = r.accel[2];
        for (int i : {0, 4, 8}) {
          msg.linear_acceleration_covariance[i] = accel_var_;
        }
      } else {
        msg.linear_acceleration_covariance[0] = -1.0;
      }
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

}  // namespace endurance_driver

PLUGINLIB_EXPORT_CLASS(endurance_driver::AhrsNodelet, nodelet::Nodelet)
