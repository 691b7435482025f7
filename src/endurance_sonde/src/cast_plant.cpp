#include "endurance_sonde/cast_plant.h"

#include <algorithm>
#include <cmath>

namespace endurance_sonde {
namespace {
constexpr double kWaterDensity = 1000.0;  // [kg/m^3] fresh lens
constexpr double kGravity = 9.81;         // [m/s^2]
}  // namespace

CastPlant::CastPlant(const CastPlantConfig& config, unsigned seed)
    : config_(config), true_spool_(config.spool), rng_(seed) {
  truth_.vehicle_depth = config_.ice_draft + 0.3;
  truth_.sonde_depth = truth_.vehicle_depth + config_.spooler_offset;
  truth_.height = bottomUnderSonde() - truth_.sonde_depth - config_.altimeter_below_port;
}

double CastPlant::bottomUnderSonde() const {
  const double spooler_depth = truth_.vehicle_depth + config_.spooler_offset;
  const double along =
      std::max(0.0, truth_.sonde_depth - spooler_depth) / std::cos(config_.cable_angle);
  const double x = along * std::sin(config_.cable_angle);
  return config_.bottom_under_vehicle + std::tan(config_.bottom_slope) * x;
}

void CastPlant::advance(double dt) {
  if (!(dt > 0.0)) return;
  const SpoolGeometry& g = config_.spool;
  const double counts_per_rad = g.gear_ratio * g.counts_per_rev / (2.0 * M_PI);
  truth_.time += dt;

  // Vehicle: rises the last 0.3 m onto the ice, then sits there with a millimetre of heave.
  const double t = truth_.time;
  const double settle = std::clamp(1.0 - t / config_.ice_pick_time, 0.0, 1.0);
  truth_.vehicle_depth = config_.ice_draft + 0.3 * settle + 0.002 * std::sin(2.0 * M_PI * t / 7.0);
  const double spooler_depth = truth_.vehicle_depth + config_.spooler_offset;

  // Servo velocity loop on the encoder-derived drum speed.
  const double meas_rate =
      static_cast<double>(truth_.encoder_counts - last_counts_) / dt / counts_per_rad;
  last_counts_ = truth_.encoder_counts;
  rate_est_ += (meas_rate - rate_est_) * std::min(1.0, dt / 0.005);
  const double inertia = config_.motor_inertia * g.gear_ratio * g.gear_ratio + config_.drum_inertia;
  const double torque_per_amp = config_.torque_constant * g.gear_ratio;  // [N m/A] at the drum
  const double kp = inertia * config_.servo_bandwidth / torque_per_amp;  // [A/(rad/s)]
  const double ki = kp * config_.servo_bandwidth / 4.0;                  // [A/rad]
  const double error = rate_cmd_ / counts_per_rad - rate_est_;
  integral_ =
      std::clamp(integral_ + ki * error * dt, -config_.current_limit, config_.current_limit);
  const double current_out =
      std::clamp(kp * error + integral_, -config_.current_limit, config_.current_limit);
  truth_.current = -current_out;  // reported positive when hauling in

  // Cable and sonde. Seated in the cradle the sonde rides with the vehicle and the cable is idle.
  if (seated_) truth_.sonde_depth = spooler_depth;
  const double cos_a = std::cos(config_.cable_angle);
  const double length = std::max(0.0, truth_.payout);
  const double along = (truth_.sonde_depth - spooler_depth) / cos_a;
  const double stretch = along - length;
  const double mass = config_.sonde_mass + config_.sonde_added_mass;
  const double k = config_.cable_ea / std::max(length, 0.3);
  const double c = 2.0 * 0.5 * std::sqrt(k * mass);
  const double r_eff = true_spool_.effectiveRadius(std::max(0.0, truth_.payout));
  const double payout_rate = drum_rate_ * r_eff;
  const double stretch_rate = sonde_v_ / cos_a - payout_rate;
  const double tension = stretch > 0.0 ? std::max(0.0, k * stretch + c * stretch_rate) : 0.0;
  truth_.tension = tension;

  // Drum: motor torque, cable torque, friction (sticks when the net torque cannot break it).
  const double drive = torque_per_amp * current_out + tension * r_eff;
  double net = drive - config_.viscous_friction * drum_rate_;
  if (std::fabs(drum_rate_) < 1e-4 && std::fabs(drive) <= config_.coulomb_friction) {
    drum_rate_ = 0.0;
  } else {
    net -=
        std::copysign(config_.coulomb_friction, std::fabs(drum_rate_) > 1e-4 ? drum_rate_ : drive);
    drum_rate_ += net / inertia * dt;
  }
  drum_angle_ += drum_rate_ * dt;
  const double counts = drum_angle_ * counts_per_rad;
  truth_.encoder_counts = static_cast<long long>(std::floor(counts));
  truth_.payout = true_spool_.payoutFromCounts(counts);

  const double bottom = bottomUnderSonde();
  const double face = truth_.sonde_depth + config_.altimeter_below_port;
  double normal = 0.0;
  if (face >= bottom) {
    truth_.bottom_contact = true;
    ever_contact_ = true;
    normal = 2e4 * (face - bottom) + 500.0 * std::max(0.0, sonde_v_);
  } else {
    truth_.bottom_contact = false;
  }
  const double drag =
      0.5 * kWaterDensity * config_.sonde_drag_area * sonde_v_ * std::fabs(sonde_v_);
  const double force = config_.sonde_wet_weight - tension * cos_a - drag - normal;
  sonde_v_ += force / mass * dt;
  truth_.sonde_depth += sonde_v_ * dt;
  if (truth_.sonde_depth < spooler_depth) {
    // Seated in the cradle.
    truth_.sonde_depth = spooler_depth;
    sonde_v_ = std::max(0.0, sonde_v_);
    seated_ = true;
  } else {
    seated_ = false;
  }
  truth_.sonde_velocity = sonde_v_;
  truth_.height = bottomUnderSonde() - truth_.sonde_depth - config_.altimeter_below_port;
  min_height_ = std::min(min_height_, truth_.height);
}

double CastPlant::motorCurrentReading() { return truth_.current + 0.05 * n01_(rng_); }

bool CastPlant::altimeterReading(double* range) {
  ++altimeter_reads_;
  const double t = truth_.time;
  bool miss = config_.altimeter_dead;
  if (t < burst_until_)
    miss = true;
  else if (u01_(rng_) < config_.altimeter_burst_rate) {
    burst_until_ = t + config_.altimeter_burst_max * (0.1 + 0.9 * u01_(rng_));
    miss = true;
  } else if (u01_(rng_) < config_.altimeter_miss)
    miss = true;
  // The beam sees the bottom along the sonde's axis (the sonde hangs along the cable).
  const double true_range = truth_.height / std::cos(config_.cable_angle);
  if (true_range > config_.altimeter_max_range || true_range <= 0.0) miss = true;
  // A soft (flocculent) floor returns a weak echo: beyond soft_bottom_range it is mostly lost.
  if (config_.soft_bottom_range > 0.0 && true_range > config_.soft_bottom_range &&
      u01_(rng_) < 0.95)
    miss = true;
  if (miss) {
    ++altimeter_misses_;
    return false;
  }
  // Clutter that travels with the sonde (a fish school, turbulence in its wake, the cable):
  // a steady echo at a short range for a second or two, as seen in real CTD altimeter records.
  if (t < clutter_until_) {
    *range = clutter_range_ + 0.02 * n01_(rng_);
    return true;
  }
  if (u01_(rng_) < config_.altimeter_clutter_rate && true_range > 1.0) {
    clutter_until_ = t + 0.5 + 1.5 * u01_(rng_);
    clutter_range_ = std::min(true_range - 0.3, 0.5 + 2.5 * u01_(rng_));
    *range = clutter_range_;
    return true;
  }
  if (u01_(rng_) < config_.altimeter_spurious) {
    // Suspended matter / the sonde's own cable (short), or a second-bottom multipath (long).
    *range = u01_(rng_) < 0.75 ? true_range * (0.05 + 0.9 * u01_(rng_)) : 2.0 * true_range;
    return true;
  }
  *range = true_range + (config_.altimeter_noise + 0.001 * true_range) * n01_(rng_);
  return true;
}

double CastPlant::altimeterMissFraction() const {
  return altimeter_reads_ > 0 ? static_cast<double>(altimeter_misses_) / altimeter_reads_ : 0.0;
}

bool CastPlant::sondeSample(SondeSampleData* sample) {
  ++sequence_;
  if (u01_(rng_) < config_.sample_loss) return false;
  sample->stamp = truth_.time;
  sample->depth = truth_.sonde_depth + config_.pressure_bias + config_.pressure_noise * n01_(rng_);
  waterColumn(truth_.sonde_depth, config_.ice_draft, &sample->values);
  for (size_t k = 0; k < kInstrumentCount; ++k) sample->values[k] *= 1.0 + 0.002 * n01_(rng_);
  sample->values[PRESSURE] = kWaterDensity * kGravity * sample->depth;
  return true;
}

double CastPlant::vehicleDepthReading() {
  return truth_.vehicle_depth + config_.vehicle_depth_noise * n01_(rng_);
}

double CastPlant::dvlAltitudeReading() {
  const double bottom_at_dvl =
      config_.bottom_under_vehicle - std::tan(config_.bottom_slope) * config_.dvl_offset;
  return bottom_at_dvl - truth_.vehicle_depth + config_.dvl_altitude_noise * n01_(rng_);
}

void CastPlant::waterColumn(double depth, double ice_draft,
                            std::array<double, kInstrumentCount>* v) {
  // West Lake Bonney style: a cold fresh lens under the ice, a sharp halocline near 12 m, warmer
  // brine below; a chlorophyll maximum above the halocline; light decaying under the ice.
  const double halo = 0.5 * (1.0 + std::tanh((depth - 12.0) / 1.0));
  (*v)[CONDUCTIVITY] = 0.05 + 8.0 * halo;  // [S/m]
  (*v)[TEMPERATURE] = 0.5 + 3.5 * halo - 0.8 * (1.0 - halo) * std::exp(-(depth - 4.0));
  (*v)[PRESSURE] = kWaterDensity * kGravity * depth;  // [Pa]
  (*v)[PH] = 8.2 - 1.2 * halo;
  (*v)[ORP] = 0.25 - 0.2 * halo;  // [V]
  (*v)[CHLOROPHYLL] = 0.5 + 3.0 * std::exp(-std::pow((depth - 10.0) / 2.0, 2));
  (*v)[TURBIDITY] = 0.3 + 0.5 * halo;
  (*v)[CDOM] = 2.0 + 6.0 * halo;
  (*v)[AMBIENT_LIGHT] = 20.0 * std::exp(-0.15 * std::max(0.0, depth - ice_draft));
}

}  // namespace endurance_sonde
