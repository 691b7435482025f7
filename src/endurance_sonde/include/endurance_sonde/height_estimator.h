// Sonde height-above-bottom estimator.
//
// A two-state Kalman filter over x = [sonde depth z (pressure port), bottom depth b] [m, down].
//  * prediction: the encoder payout change moves z one-for-one (the cable hangs about vertically;
//    cable angle and stretch are process noise proportional to the payout change);
//  * the sonde's pressure depth measures z;
//  * the depth implied by the payout (spooler depth under the ice + payout) measures z weakly and
//    only while the pressure depth is stale, so a dead pressure channel still leaves a bound;
//  * the altimeter range measures b - z - altimeter_offset; returns are gated by their innovation,
//    and a bottom outside the gate is only accepted after several mutually consistent returns;
//  * the bottom prior (vehicle depth + DVL altitude, or the known bottom depth at the grid point)
//    initialises b with its own sigma.
// Out-of-gate returns re-initialise the bottom only when several agree in implied bottom depth
// for a while and the sonde moved meanwhile (a near-field echo travels with the sonde); a
// stationary sonde only accepts a shallower bottom beyond the near field (a multipath echo at
// twice the range would pull it deeper, the unsafe way). Returns while the sonde is not
// submerged and measurements stamped far behind the filter are ignored (both seen in real data).
// Between altimeter returns the bottom is coasted (slow random walk for lateral drift over a
// sloping floor), which is what makes dropouts of any length survivable.
#pragma once

#include <deque>
#include <string>

namespace endurance_sonde {
enum class EstimatorState {
  UNINITIALIZED,                      // no sonde depth yet
  ALTIMETER_LOCKED,                   // an altimeter return was accepted within lock_timeout
  DEAD_RECKONING_ON_BOTTOM_ESTIMATE,  // altimeter silent; bottom from earlier returns
  DEAD_RECKONING_ON_PRIOR,            // altimeter never accepted; bottom from the DVL / map prior
  LOST                                // no bottom estimate, or its sigma is beyond the limit
};
const char* toString(EstimatorState state);

enum class BottomSource { NONE, DVL_ALTITUDE, KNOWN_DEPTH, ALTIMETER };

enum class AltimeterVerdict {
  ACCEPTED,
  DROPOUT,        // no echo or outside the instrument's range
  REJECTED_GATE,  // inconsistent with the estimate (spurious return)
  REACQUIRED,     // consistent returns away from the estimate: bottom re-initialised on them
  NOT_READY,      // no sonde depth yet, or the sonde is not submerged
  STALE           // stamp far behind the filter time (clock glitch)
};

struct EstimatorConfig {
  double pressure_sigma = 0.02;            // [m] sonde pressure-depth noise
  double altimeter_sigma = 0.02;           // [m] altimeter range noise at zero range
  double altimeter_sigma_per_m = 0.002;    // [m/m] range-proportional part
  double altimeter_min_range = 0.1;        // [m] PA500 blanking
  double altimeter_max_range = 50.0;       // [m] PA500 maximum
  double altimeter_offset = 0.0;           // [m] transducer below the pressure port, positive down
  double payout_scale_sigma = 0.02;        // [-] relative error of depth change from payout
  double payout_depth_sigma = 0.1;         // [m] absolute depth from payout, at zero payout
  double payout_depth_sigma_per_m = 0.03;  // [m/m] its growth with payout (cable angle)
  double pressure_stale_time = 1.0;        // [s] after which the payout depth is used
  double sonde_process_sigma = 0.01;       // [m/sqrt(s)]
  double bottom_process_sigma = 0.005;     // [m/sqrt(s)] lateral drift over a sloping floor
  double gate_sigma = 3.0;                 // [-] innovation gate
  double gate_floor = 0.05;                // [m] minimum gate half-width
  int reacquire_count = 4;                 // consistent out-of-gate returns to re-lock
  double reacquire_spread = 0.15;          // [m] their maximum spread in implied bottom depth
  double reacquire_window = 5.0;           // [s] they must fall within this time
  double reacquire_min_span = 0.5;         // [s] ... and last at least this long
  double reacquire_min_motion = 0.3;       // [m] ... while the sonde moved this much
  double near_field_range = 3.0;           // [m] echoes closer may come from the sonde's frame
  double lock_timeout = 1.5;               // [s] locked while the last return is this recent
  double max_height_sigma = 0.6;           // [m] beyond this the estimate is LOST
  double max_stamp_lag = 0.5;              // [s] older measurements are dropped as stale
  double min_submergence = 0.2;            // [m] sonde depth below which echoes are ignored
};

std::string validateEstimatorConfig(const EstimatorConfig& config);

struct HeightEstimate {
  EstimatorState state = EstimatorState::UNINITIALIZED;
  BottomSource bottom_source = BottomSource::NONE;
  double stamp = 0.0;                 // [s]
  double sonde_depth = 0.0;           // [m] pressure port
  double sonde_depth_sigma = 0.0;     // [m]
  double bottom_depth = 0.0;          // [m]
  double bottom_depth_sigma = 0.0;    // [m]
  double height = 0.0;                // [m] altimeter transducer above the bottom
  double height_sigma = 0.0;          // [m]
  double time_since_altimeter = 1e9;  // [s] since the last accepted return
  int accepted_returns = 0;
  int rejected_returns = 0;
  int dropouts = 0;
  int stale_measurements = 0;
};

class HeightEstimator {
 public:
  explicit HeightEstimator(const EstimatorConfig& config = EstimatorConfig());

  void reset();
  // Bottom depth prior [m] with its sigma [m]; replaces the bottom only while no altimeter return
  // has been accepted (a measured bottom beats a prior).
  void setBottomPrior(double stamp, double bottom_depth, double sigma, BottomSource source);
  // Encoder payout [m] and the spooler's (cable exit) depth under the ice [m]; call at the
  // spooler state rate.
  void updatePayout(double stamp, double payout, double spooler_depth);
  void updatePressure(double stamp, double depth);
  // range [m]; valid = false for a line without echo.
  AltimeterVerdict updateAltimeter(double stamp, double range, bool valid = true);

  HeightEstimate estimate(double stamp) const;
  bool hasSondeDepth() const { return have_depth_; }

 private:
  void predictTo(double stamp);
  void updateDepth(double z, double variance);
  bool stale(double stamp);

  EstimatorConfig config_;
  bool have_depth_ = false;
  bool have_bottom_ = false;
  bool ever_locked_ = false;
  BottomSource bottom_source_ = BottomSource::NONE;
  double stamp_ = 0.0;
  double z_ = 0.0, b_ = 0.0;                     // [m]
  double p_zz_ = 0.0, p_zb_ = 0.0, p_bb_ = 0.0;  // [m^2]
  bool have_payout_ = false;
  double last_payout_ = 0.0;
  double last_pressure_stamp_ = -1e9;
  double last_altimeter_stamp_ = -1e9;
  int accepted_ = 0, rejected_ = 0, dropouts_ = 0, stale_ = 0;
  struct Candidate {
    double stamp;
    double bottom;       // [m] implied bottom depth
    double sonde_depth;  // [m] sonde depth when it was seen
  };
  std::deque<Candidate> candidates_;
};

}  // namespace endurance_sonde
