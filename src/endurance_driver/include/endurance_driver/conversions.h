// Decoded instrument records -> ROS messages, shared by the driver nodelets and by anything that
// decodes the same bytes without a node (the end-to-end mission benchmark). Headers get their
// frame here; the time of validity is the caller's (DriverNodelet::validityStamp).
#pragma once

#include <endurance_msgs/Dvl.h>
#include <endurance_msgs/UsblFix.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>

#include <string>

#include "endurance_driver/protocol/mip.h"
#include "endurance_driver/protocol/paroscientific.h"
#include "endurance_driver/protocol/pd0.h"
#include "endurance_driver/protocol/psimssb.h"

namespace endurance_driver {
namespace conversions {

struct ImuVariances {
  double orientation = 1e-4;  // [rad^2]
  double gyro = 4e-6;         // [(rad/s)^2]
  double accel = 4e-4;        // [(m/s^2)^2]
};

/// MIP AHRS record -> REP-145 sensor_msgs/Imu (ENU/FLU; covariance[0] = -1 for a field the
/// record did not carry).
sensor_msgs::Imu toImu(const protocol::mip::AhrsSample& s, const std::string& frame_id,
                       const ImuVariances& var);

/// PD0 ensemble -> endurance_msgs/Dvl in `frame_id` (FLU). `beam_angle` [rad] is used when the
/// ensemble does not carry one. Sets *unsupported_frame when the instrument has bottom lock but
/// outputs earth or beam coordinates (no vehicle velocity then). instrument_time is set from the
/// ensemble clock; header.stamp and arrival_time are the caller's.
endurance_msgs::Dvl toDvl(const protocol::pd0::Ensemble& e, const std::string& frame_id,
                          double beam_angle, double velocity_var, bool* unsupported_frame);

/// The Dvl's velocity as a TwistWithCovarianceStamped (angular rates unknown: large variance).
geometry_msgs::TwistWithCovarianceStamped toTwist(const endurance_msgs::Dvl& dvl,
                                                  double velocity_var);

/// Digiquartz pressure [Pa absolute] -> sensor_msgs/FluidPressure.
sensor_msgs::FluidPressure toFluidPressure(const protocol::paro::PressureSample& s,
                                           const std::string& frame_id, double variance);

struct UsblErrorModel {
  double sigma_base = 0.9;         // [m] horizontal 1-sigma = base + per_range x range
  double sigma_per_range = 0.019;  // [m/m]
  double sigma_vertical = 10.0;    // [m]
};

/// $PSIMSSB fix -> endurance_msgs/UsblFix in `frame_id` (FLU) for Cartesian heading-up output;
/// otherwise NaN position and *unsupported_frame set. header.stamp, instrument_time and
/// arrival_time are the caller's.
endurance_msgs::UsblFix toUsblFix(const protocol::psimssb::UsblFix& f, const std::string& frame_id,
                                  const UsblErrorModel& model, bool* unsupported_frame);

}  // namespace conversions
}  // namespace endurance_driver
