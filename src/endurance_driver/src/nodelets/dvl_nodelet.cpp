// DVL (Teledyne RDI PD0) -> endurance_msgs/Dvl on dvl/data and
// geometry_msgs/TwistWithCovarianceStamped on dvl/twist (vehicle velocity over the bottom in
// dvl_link, FLU). The DVL must output ship or instrument coordinates (EX command); in earth
// or beam coordinates only the per-beam data and bottom lock are published.
#include <endurance_msgs/Dvl.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <pluginlib/class_list_macros.hpp>

#include <cmath>
#include <limits>

#include "endurance_driver/nodelets/driver_nodelet.h"
#include "endurance_driver/protocol/pd0.h"

namespace endurance_driver {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

class DvlNodelet : public DriverNodelet {
 public:
  ~DvlNodelet() override { stopWorker(); }

 protected:
  std::string protocol() const override { return "pd0"; }
  std::string defaultFrameId() const override { return "dvl_link"; }
  double defaultExpectedRate() const override { return 5.0; }

  void configure(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    velocity_var_ = std::pow(checkedParam(pnh, "velocity_stddev", 0.01, 1e-6, 10.0), 2);
    beam_angle_ = checkedParam(pnh, "beam_angle", 30.0, 0.0, 45.0) * M_PI / 180.0;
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
    using protocol::pd0::CoordinateFrame;
    endurance_msgs::Dvl msg;
    msg.header.stamp = validityStamp(e.variable.has_time, e.variable.time, arrival);
    msg.header.frame_id = frame_id_;
    if (e.variable.has_time) {
      msg.instrument_time = ros::Time(e.variable.time);
    }
    msg.arrival_time = arrival;
    msg.ensemble_number = e.variable.ensemble_number;
    msg.velocity_mode = endurance_msgs::Dvl::VELOCITY_MODE_BOTTOM;
    msg.coordinate_mode = static_cast<std::uint8_t>(e.fixed.frame());
    msg.bottom_lock = e.bottomLock();
    msg.sound_speed = e.variable.speed_of_sound;
    msg.temperature = e.variable.temperature;
    msg.salinity = e.variable.salinity;
    const double angle = protocol::pd0::beamAngle(e, beam_angle_);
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
    const bool body_frame = e.fixed.frame() == CoordinateFrame::kShip ||
                            e.fixed.frame() == CoordinateFrame::kInstrument;
    std::array<double, 3> v{};
    const bool have_velocity = protocol::pd0::vehicleVelocityFlu(e, &v);
    msg.velocity_covar.fill(0.0);
    if (have_velocity) {
      msg.velocity.x = v[0];
      msg.velocity.y = v[1];
      msg.velocity.z = v[2];
      msg.error_velocity = b.velocity[3];
      for (int i : {0, 4, 8}) {
        msg.velocity_covar[i] = velocity_var_;
      }
      msg.speed_gnd = std::hypot(msg.velocity.x, msg.velocity.y);
    } else {
      if (msg.bottom_lock && !body_frame) {
        NODELET_WARN_ONCE(
            "%s: DVL outputs %s coordinates; set ship coordinates (EX) to get a "
            "velocity",
            device_name_.c_str(), e.fixed.frame() == CoordinateFrame::kEarth ? "earth" : "beam");
      }
      msg.velocity.x = msg.velocity.y = msg.velocity.z = kNaN;
      msg.error_velocity = kNaN;
      msg.speed_gnd = kNaN;
      msg.velocity_covar[0] = -1.0;
    }
    dvl_pub_.publish(msg);
    if (have_velocity) {
      geometry_msgs::TwistWithCovarianceStamped t;
      t.header = msg.header;
      t.twist.twist.linear = msg.velocity;
      for (int i = 0; i < 36; ++i) {
        t.twist.covariance[i] = 0.0;
      }
      t.twist.covariance[0] = t.twist.covariance[7] = t.twist.covariance[14] = velocity_var_;
      // Angular rates unknown to a DVL: very large variance.
      t.twist.covariance[21] = t.twist.covariance[28] = t.twist.covariance[35] = 1e6;
      twist_pub_.publish(t);
    }
  }

  protocol::pd0::Pd0Parser parser_;
  ros::Publisher dvl_pub_;
  ros::Publisher twist_pub_;
  double velocity_var_ = 1e-4;  // [(m/s)^2]
  double beam_angle_ = 0.5;     // [rad] fallback when the ensemble does not say
};

}  // namespace endurance_driver

PLUGINLIB_EXPORT_CLASS(endurance_driver::DvlNodelet, nodelet::Nodelet)
