#include "endurance_sim/emulators/device_models.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "model_util.h"

namespace endurance_sim {
namespace emulators {

// ------------------------------------------------------------------------------------- DVL
DvlModel::DvlModel(const DvlConfig& config, std::uint32_t seed) : config_(config), rng_(seed) {}

double DvlModel::assumedSoundSpeed(double temperature, double depth) const {
  if (config_.sound_speed > 0.0) {
    return config_.sound_speed;
  }
  return WaterColumn::soundSpeed(temperature, config_.salinity, depth);
}

double DvlModel::beamRange(const LakeWorld& world, const Eigen::Vector3d& from,
                           const Eigen::Vector3d& direction, double max_range) {
  constexpr double kStep = 0.25;  // [m]; the bathymetry varies over tens of metres
  auto below = [&](double s) {
    const Eigen::Vector3d p = from + s * direction;
    return p.z() <= world.bottomZ(p.x(), p.y());
  };
  if (below(0.0)) {
    return 0.0;
  }
  double s0 = 0.0;
  for (double s = kStep; s <= max_range + kStep; s += kStep) {
    const Eigen::Vector3d p = from + s * direction;
    if (p.z() > 0.0) {
      break;  // the beam left the water column upwards
    }
    if (below(s)) {
      double lo = s0, hi = s;
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (below(mid) ? hi : lo) = mid;
      }
      return hi <= max_range ? hi : std::numeric_limits<double>::infinity();
    }
    s0 = s;
  }
  return std::numeric_limits<double>::infinity();
}

pd0::Ensemble DvlModel::ping(const Truth& truth, const LakeWorld& world, const FaultSet& faults) {
  const VehicleState& st = truth.state;
  const Eigen::Matrix3d rot = st.orientation.toRotationMatrix();
  const Eigen::Vector3d origin = st.position + rot * config_.mount;
  const double angle = config_.beam_angle * M_PI / 180.0;
  const double s = std::sin(angle), c = std::cos(angle);
  // RDI convex Janus head looking down: beam 1 port, 2 starboard, 3 forward, 4 aft (FLU; RDI's
  // coordinate-transformation manual, sec. 5.3: X = a (b1 - b2) positive toward beam 2).
  const std::array<Eigen::Vector3d, 4> beams = {
      Eigen::Vector3d(0, s, -c), Eigen::Vector3d(0, -s, -c), Eigen::Vector3d(s, 0, -c),
      Eigen::Vector3d(-s, 0, -c)};
  const WaterProperties water = world.waterAt(-origin.z());

  pd0::Ensemble e;
  e.fixed.firmware_version = 51;
  e.fixed.firmware_revision = 41;
  // 600 kHz (011), convex (bit 3), down-looking (bit 7 clear), 30 deg (bits 8-9 = 10), 4 beams.
  e.fixed.system_configuration = 0x420B;
  e.fixed.num_beams = 4;
  e.fixed.num_cells = 0;
  e.fixed.pings_per_ensemble = 1;
  e.fixed.coord_transform = 0x14;  // EX: ship coordinates, tilts used
  e.fixed.beam_angle = static_cast<std::uint8_t>(std::lround(config_.beam_angle));
  e.fixed.serial_number = 4242;
  e.variable.ensemble_number = ++ensemble_;
  e.variable.has_time = true;
  e.variable.time = kInstrumentEpoch + truth.time;
  // The Doppler shift measures speed in units of the sound speed: a piston head reports
  // v_true x c_assumed / c_true.
  const double c_assumed = assumedSoundSpeed(water.temperature, std::max(0.0, -origin.z()));
  const double sound_speed_scale = c_assumed / water.sound_speed;
  e.variable.speed_of_sound = c_assumed;
  e.variable.transducer_depth = std::max(0.0, -origin.z());
  double heading = M_PI / 2.0 - yawOf(st.orientation);  // compass, clockwise from north
  heading = std::fmod(heading + 4.0 * M_PI, 2.0 * M_PI);
  e.variable.heading = heading;
  const Eigen::Vector3d fwd = rot * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d left = rot * Eigen::Vector3d::UnitY();
  e.variable.pitch = std::asin(std::max(-1.0, std::min(1.0, fwd.z())));
  e.variable.roll = -std::asin(std::max(-1.0, std::min(1.0, left.z())));  // starboard down +
  e.variable.salinity = config_.salinity;  // the ES setting the instrument works with
  e.variable.temperature = water.temperature;
  e.variable.has_pressure = true;
  e.variable.pressure = water.pressure - WaterColumn::kAtmosphere;

  e.has_bottom_track = true;
  pd0::BottomTrack& bt = e.bottom_track;
  bt.pings_per_ensemble = 1;
  bt.corr_mag_min = 220;
  bt.eval_amp_min = 30;
  bt.percent_good_min = 0;
  bt.error_velocity_max = 1000;
  bt.max_depth = static_cast<std::uint16_t>(std::lround(config_.max_range * 10.0));
  const bool blinded = faults.active(Fault::kDvlBubbles) && chance(rng_, config_.bubbles_dropout);
  int good = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double slant = beamRange(world, origin, rot * beams[i], config_.max_range / c);
    double vertical = slant * c + gauss(rng_, config_.range_noise);  // RDI: vertical range
    const bool ok = std::isfinite(slant) && !blinded && !faults.active(Fault::kDvlMinRange) &&
                    vertical >= config_.min_range && vertical <= config_.max_range;
    bt.range[i] = ok ? vertical : kNaN;
    bt.correlation[i] = ok ? 250 : 0;
    bt.eval_amplitude[i] = ok ? 120 : 0;
    bt.percent_good[i] = ok ? 100 : 0;
    good += ok ? 1 : 0;
  }
  // Velocity of the DVL over the bottom (FLU), with scale-factor bias and noise.
  double noise = config_.velocity_noise;
  if (faults.active(Fault::kDvlBubbles)) {
    noise = std::hypot(noise, config_.bubbles_velocity_noise);
  }
  // The head's axes are the DVL frame turned by the mounting's misalignment.
  const Eigen::Matrix3d misaligned =
      (Eigen::AngleAxisd(config_.misalignment.z(), Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(config_.misalignment.y(), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(config_.misalignment.x(), Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d v =
      misaligned.transpose() * (st.linear_velocity + st.angular_velocity.cross(config_.mount)) *
          ((1.0 + config_.scale_factor_bias) * sound_speed_scale) +
      Eigen::Vector3d(gauss(rng_, noise), gauss(rng_, noise), gauss(rng_, noise));
  if (good >= 3) {
    // Ship axes (1 starboard, 2 forward, 3 up), velocity of the bottom relative to the DVL.
    bt.velocity = {v.y(), -v.x(), -v.z(), good == 4 ? gauss(rng_, noise) : 0.0};
  } else {
    bt.velocity = {kNaN, kNaN, kNaN, kNaN};
  }
  return e;
}

}  // namespace emulators
}  // namespace endurance_sim
