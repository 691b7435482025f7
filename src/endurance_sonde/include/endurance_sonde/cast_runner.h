// Runs the profiler against the physical cast plant: the glue a spooler driver, the sonde and
// altimeter drivers and the navigation would be on the vehicle (rates, unit conversions, the
// bottom prior from the DVL). No ROS.
#pragma once

#include <random>

#include "endurance_sonde/cast_plant.h"
#include "endurance_sonde/profiler.h"

namespace endurance_sonde {
struct CastScenario {
  CastPlantConfig plant;
  ProfileGoal goal;
  unsigned seed = 1;
  double prior_sigma = 0.5;  // [m] sigma the DVL-derived bottom prior is given
  bool use_prior = true;
  double preempt_at = -1.0;  // [s] preempt the cast at this time (< 0: never)
  double max_time = 3600.0;  // [s]
};

struct CastReport {
  Outcome outcome = Outcome::NONE;
  bool bottom_contact = false;
  double min_true_height = 0.0;      // [m] over the whole cast
  bool turned_around = false;        // reached the target and started the ascent
  double true_height_at_turn = 0.0;  // [m] altimeter face above the bottom at the turn-around
  double estimated_height_at_turn = 0.0;
  double bins_filled = 0.0;   // [0, 1] from the start depth to the deepest sample
  double duration = 0.0;      // [s] goal accepted -> stowed
  double water_column = 0.0;  // [m] from the ice (vehicle) to the bottom under the sonde
  double altimeter_miss_fraction = 0.0;
  size_t samples = 0;
  unsigned images = 0;
  double final_payout = 0.0;  // [m] true payout at the end
  double max_payout = 0.0;    // [m] true
};

// A randomised cast: bottom 5-40 m below the ice, ice 3-6 m thick, slope, cable angle, sonde
// weight, cable diameter tolerance, pressure bias, altimeter dropouts (bursts up to 5 s, 30 %
// missing overall) and spurious echoes.
CastScenario randomScenario(std::mt19937& rng, double water_column_min = 5.0,
                            double water_column_max = 40.0);

CastReport runCast(const CastScenario& scenario, const ProfilerConfig& config);

}  // namespace endurance_sonde
