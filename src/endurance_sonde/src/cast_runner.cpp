#include "endurance_sonde/cast_runner.h"

#include <algorithm>
#include <cmath>

namespace endurance_sonde {
namespace {
// The mission's ice-pick state as this harness stands in for it: SETTLED while the vehicle touches
// the ice and its filtered depth rate is at most this, RISING otherwise.
constexpr double kSettledDepthRate = 0.03;  // [m/s]
}  // namespace

CastScenario randomScenario(std::mt19937& rng, double water_column_min, double water_column_max) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  CastScenario s;
  s.seed = static_cast<unsigned>(rng());
  CastPlantConfig& p = s.plant;
  p.ice_draft = uniform(3.0, 6.0);
  p.bottom_under_vehicle = p.ice_draft + uniform(water_column_min, water_column_max);
  p.bottom_slope = uniform(-0.15, 0.15);  // up to ~9 degrees
  p.cable_angle = uniform(0.0, 0.1);      // up to ~6 degrees of drift
  p.sonde_wet_weight = uniform(25.0, 35.0);
  p.spool.cable_diameter *= uniform(0.98, 1.03);  // cable tolerance: the model is off
  p.spool.layer_pitch = p.spool.cable_diameter;
  p.pressure_bias = 0.02 * std::clamp(std::normal_distribution<double>(0.0, 1.0)(rng), -3.0, 3.0);
  p.ice_pick_time = uniform(0.5, 5.0);
  p.dvl_offset = uniform(0.5, 1.5);
  return s;
}

CastReport runCast(const CastScenario& sc, const ProfilerConfig& config) {
  CastPlant plant(sc.plant, sc.seed);
  Profiler profiler(config);
  const SpoolKinematics& model = profiler.kinematics();  // the driver's (nominal) drum model
  std::mt19937 rng(sc.seed ^ 0x5eed);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);

  const double dt = 0.002;              // [s] plant step
  const double spooler_period = 0.05;   // [s] 20 Hz spooler state + profiler step
  const double altimeter_period = 0.1;  // [s] 10 Hz
  const double sample_period = 0.1;     // [s] 10 Hz sonde lines
  double next_spooler = 0.0;
  double next_altimeter = 0.03;
  double next_sample = 0.06 + jitter(rng);
  long long last_counts = 0;
  double last_spooler_t = 0.0;

  CastReport report;
  std::string error;
  bool started = false;
  bool preempted = false;
  Phase last_phase = Phase::IDLE;
  double vehicle_depth_filtered = plant.vehicleDepthReading();
  double last_vehicle_depth = vehicle_depth_filtered;
  double depth_rate = 0.0;

  for (double t = 0.0; t < sc.max_time; t += dt) {
    plant.advance(dt);
    const double now = plant.truth().time;
    report.max_payout = std::max(report.max_payout, plant.truth().payout);

    if (now >= next_sample) {
      next_sample += sample_period + jitter(rng);
      SondeSampleData sample;
      if (plant.sondeSample(&sample)) profiler.addSample(sample);
    }
    if (now >= next_altimeter) {
      next_altimeter += altimeter_period;
      double range = 0.0;
      const bool echo = plant.altimeterReading(&range);
      profiler.addAltimeter(now, range, echo);
    }
    if (now < next_spooler) continue;
    next_spooler += spooler_period;

    // Navigation side: vehicle depth (filtered like the nav filter would), DVL; mission side: the
    // ice-pick state.
    const double depth = plant.vehicleDepthReading();
    vehicle_depth_filtered += 0.2 * (depth - vehicle_depth_filtered);
    VehicleInput vehicle;
    vehicle.stamp = now;
    vehicle.valid = true;
    vehicle.depth = vehicle_depth_filtered;
    depth_rate +=
        0.05 * ((vehicle_depth_filtered - last_vehicle_depth) / spooler_period - depth_rate);
    last_vehicle_depth = vehicle_depth_filtered;
    profiler.updateVehicle(vehicle);
    IcePickInput ice_pick;
    ice_pick.stamp = now;
    ice_pick.valid = true;
    ice_pick.settled = plant.icePicked() && std::fabs(depth_rate) <= kSettledDepthRate;
    ice_pick.state = ice_pick.settled ? "SETTLED" : "RISING";
    profiler.updateIcePick(ice_pick);

    // Spooler driver: counts -> payout with its drum model; rate from the count difference.
    SpoolerInput spooler;
    spooler.stamp = now;
    spooler.valid = true;
    const long long counts = plant.encoderCounts();
    spooler.payout = model.payoutFromCounts(static_cast<double>(counts));
    spooler.payout_rate =
        now > last_spooler_t
            ? model.payoutRateFromCountRate(
                  static_cast<double>(counts - last_counts) / (now - last_spooler_t),
                  spooler.payout)
            : 0.0;
    last_counts = counts;
    last_spooler_t = now;
    spooler.motor_current = plant.motorCurrentReading();

    if (!started && now >= 0.2) {
      // The mission asks for the cast as soon as the vehicle reports the ice-pick.
      if (sc.use_prior)
        profiler.setBottomPrior(now, vehicle.depth + plant.dvlAltitudeReading(), sc.prior_sigma,
                                BottomSource::DVL_ALTITUDE);
      started = profiler.startCast(sc.goal, now, &error);
      if (!started) {
        report.outcome = Outcome::REJECTED;
        return report;
      }
    }
    if (started && !preempted && sc.preempt_at >= 0.0 && now >= sc.preempt_at) {
      preempted = true;
      profiler.requestPreempt(now);
    }
    const SpoolCommandOut cmd = profiler.step(spooler);
    const Phase phase = profiler.phase();
    if ((phase == Phase::IMAGING || phase == Phase::ASCENDING || phase == Phase::STOWING) &&
        (last_phase == Phase::SETTLING || last_phase == Phase::DESCENDING)) {
      report.turned_around = true;
      report.true_height_at_turn = plant.truth().height;
      report.estimated_height_at_turn = profiler.result().final_height;
    }
    last_phase = phase;
    if (cmd.mode == SpoolCommandOut::Mode::VELOCITY)
      plant.setMotorRateCommand(model.countRateFromPayoutRate(cmd.payout_rate, spooler.payout));
    else
      plant.stop();
    if (started && !profiler.active()) break;
  }

  const ProfileResult& r = profiler.result();
  report.outcome = r.outcome;
  report.bottom_contact = plant.everTouchedBottom();
  report.min_true_height = plant.minHeight();
  report.duration = r.duration;
  report.samples = r.samples;
  report.images = r.images_taken;
  report.final_payout = plant.truth().payout;
  report.water_column = sc.plant.bottom_under_vehicle - sc.plant.ice_draft;
  report.altimeter_miss_fraction = plant.altimeterMissFraction();
  if (r.samples > 0)
    report.bins_filled = profiler.binner().filledFraction(r.start_depth, r.deepest_depth);
  return report;
}

}  // namespace endurance_sonde
