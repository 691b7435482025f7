#include "endurance_driver/conversions.h"

#include <cmath>
#include <limits>

namespace endurance_driver {
namespace conversions {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

sensor_msgs::Imu toImu(const protocol::mip::AhrsSample& s, const std::string& frame_id,
                       const ImuVariances& var) {
  sensor_msgs::Imu msg;
  msg.header.frame_id = frame_id;
  const protocol::mip::Rep145 r = protocol::mip::toRep145(s);
  if (s.has_quaternion) {
    const auto& q = r.q_enu_flu;
    msg.orientation.w = q[0];
    msg.orientation.x = q[1];
    msg.orientation.y = q[2];
    msg.orientation.z = q[3];
    for (int i : {0, 4, 8}) {
      msg.orientation_covariance[i] = var.orientation;
    }
  } else {
    msg.orientation_covariance[0] = -1.0;
  }
  if (s.has_gyro) {
    msg.angular_velocity.x = r.gyro[0];
    msg.angular_velocity.y = r.gyro[1];
    msg.angular_velocity.z = r.gyro[2];
    for (int i : {0, 4, 8}) {
      msg.angular_velocity_covariance[i] = var.gyro;
    }
  } else {
    msg.angular_velocity_covariance[0] = -1.0;
  }
  if (s.has_accel) {
    msg.linear_acceleration.x = r.accel[0];
    msg.linear_acceleration.y = r.accel[1];
    msg.linear_acceleration.z = r.accel[2];
    for (int i : {0, 4, 8}) {
      msg.linear_acceleration_covariance[i] = var.accel;
    }
  } else {
    msg.linear_acceleration_covariance[0] = -1.0;
  }
  return msg;
}

endurance_msgs::Dvl toDvl(const protocol::pd0::Ensemble& e, const std::string& frame_id,
                          double beam_angle, double velocity_var, bool* unsupported_frame) {
  using protocol::pd0::CoordinateFrame;
  endurance_msgs::Dvl msg;
  msg.header.frame_id = frame_id;
  if (e.variable.has_time) {
    msg.instrument_time = ros::Time(e.variable.time);
  }
  msg.ensemble_number = e.variable.ensemble_number;
  msg.velocity_mode = endurance_msgs::Dvl::VELOCITY_MODE_BOTTOM;
  msg.coordinate_mode = static_cast<std::uint8_t>(e.fixed.frame());
  msg.bottom_lock = e.bottomLock();
  msg.sound_speed = e.variable.speed_of_sound;
  msg.temperature = e.variable.temperature;
  msg.salinity = e.variable.salinity;
  const double angle = protocol::pd0::beamAngle(e, beam_angle);
  const auto dirs = protocol::pd0::beamUnitVectorsFlu(angle);
  const auto& b = e.bottom_track;
  int good = 0;
  for (int i = 0; i < 4; ++i) {
    msg.beam_unit_vec[i].x = dirs[i][0];
    msg.beam_unit_vec[i].y = dirs[i][1];
    msg.beam_unit_vec[i].z = dirs[i][2];
    const bool valid = e.has_bottom_track && std::isfinite(b.range[i]);
    msg.beam_valid[i] = valid;
    msg.range[i] = valid ? protocol::pd0::slantRange(b.range[i], angle) : kNaN;  // along the beam
    msg.range_covar[i] = -1.0;
    msg.beam_velocity[i] =
        (e.fixed.frame() == CoordinateFrame::kBeam && valid) ? b.velocity[i] : kNaN;
    msg.beam_velocity_covar[i] = -1.0;
    msg.beam_correlation[i] = b.correlation[i];
    msg.beam_amplitude[i] = b.eval_amplitude[i];
    msg.beam_percent_good[i] = b.percent_good[i];
    good += valid ? 1 : 0;
  }
  msg.num_good_beams = static_cast<std::uint8_t>(good);
  msg.three_beam_solution = e.threeBeamSolution();
  msg.altitude = protocol::pd0::altitude(e);
  msg.course_gnd = kNaN;
  const bool body_frame =
      e.fixed.frame() == CoordinateFrame::kShip || e.fixed.frame() == CoordinateFrame::kInstrument;
  std::array<double, 3> v{};
  const bool have_velocity = protocol::pd0::vehicleVelocityFlu(e, &v);
  msg.velocity_covar.fill(0.0);
  if (unsupported_frame) {
    *unsupported_frame = !have_velocity && msg.bottom_lock && !body_frame;
  }
  if (have_velocity) {
    msg.velocity.x = v[0];
    msg.velocity.y = v[1];
    msg.velocity.z = v[2];
    msg.error_velocity = b.velocity[3];
    for (int i : {0, 4, 8}) {
      msg.velocity_covar[i] = velocity_var;
    }
    msg.speed_gnd = std::hypot(msg.velocity.x, msg.velocity.y);
  } else {
    msg.velocity.x = msg.velocity.y = msg.velocity.z = kNaN;
    msg.error_velocity = kNaN;
    msg.speed_gnd = kNaN;
    msg.velocity_covar[0] = -1.0;
  }
  return msg;
}

geometry_msgs::TwistWithCovarianceStamped toTwist(const endurance_msgs::Dvl& dvl,
                                                  double velocity_var) {
  geometry_msgs::TwistWithCovarianceStamped t;
  t.header = dvl.header;
  t.twist.twist.linear = dvl.velocity;
  for (int i = 0; i < 36; ++i) {
    t.twist.covariance[i] = 0.0;
  }
  t.twist.covariance[0] = t.twist.covariance[7] = t.twist.covariance[14] = velocity_var;
  // Angular rates unknown to a DVL: very large variance.
  t.twist.covariance[21] = t.twist.covariance[28] = t.twist.covariance[35] = 1e6;
  return t;
}

sensor_msgs::FluidPressure toFluidPressure(const protocol::paro::PressureSample& s,
                                           const std::string& frame_id, double variance) {
  sensor_msgs::FluidPressure p;
  p.header.frame_id = frame_id;
  p.fluid_pressure = s.pressure;
  p.variance = variance;
  return p;
}

endurance_msgs::UsblFix toUsblFix(const protocol::psimssb::UsblFix& f, const std::string& frame_id,
                                  const UsblErrorModel& model, bool* unsupported_frame) {
  endurance_msgs::UsblFix msg;
  msg.header.frame_id = frame_id;
  msg.transponder_id = f.transponder;
  msg.status =
      f.status_ok ? endurance_msgs::UsblFix::STATUS_OK : endurance_msgs::UsblFix::STATUS_INVALID;
  msg.error_code = f.error_code;
  msg.orientation = f.orientation == 'H'   ? endurance_msgs::UsblFix::ORIENTATION_HEADING_UP
                    : f.orientation == 'N' ? endurance_msgs::UsblFix::ORIENTATION_NORTH_UP
                                           : endurance_msgs::UsblFix::ORIENTATION_EAST_UP;
  msg.filter = std::string(1, f.filter);
  msg.expected_accuracy = f.expected_accuracy;
  msg.position_covariance.fill(0.0);
  const bool cartesian_heading_up = f.coord_system == 'C' && f.orientation == 'H';
  if (unsupported_frame) {
    *unsupported_frame = !cartesian_heading_up;
  }
  if (cartesian_heading_up) {
    f.toFlu(&msg.position.x, &msg.position.y, &msg.position.z);
    msg.range = std::sqrt(f.x * f.x + f.y * f.y + f.depth * f.depth);
    const double sh = model.sigma_base + model.sigma_per_range * msg.range;
    msg.position_covariance[0] = msg.position_covariance[4] = sh * sh;
    msg.position_covariance[8] = model.sigma_vertical * model.sigma_vertical;
  } else {
    msg.position.x = msg.position.y = msg.position.z = kNaN;
    msg.range = kNaN;
    msg.position_covariance[0] = -1.0;
  }
  return msg;
}

}  // namespace conversions
}  // namespace endurance_driver
