// Spool (winch drum) kinematics: encoder counts <-> cable payout with cable layering.
//
// The cable is wound in layers on a drum of bare radius `drum_radius`. Every layer holds
// `turns_per_layer = floor(drum_width / cable_diameter)` turns; the cable centre of layer k sits at
// radius r_k = drum_radius + cable_diameter / 2 + k * layer_pitch. The wound length as a function
// of the turns on the drum is piecewise linear and strictly increasing, so the mapping between
// encoder counts and payout is exact and invertible everywhere (outside [0, cable_length] it is
// extended linearly so that faults stay observable instead of being clamped away).
#pragma once

#include <cstdint>
#include <string>

namespace endurance_sonde {
struct SpoolGeometry {
  double drum_radius = 0.05;       // [m] bare drum core radius
  double cable_diameter = 0.004;   // [m]
  double layer_pitch = 0.004;      // [m] radial growth per layer (= diameter for square stacking)
  double drum_width = 0.10;        // [m] usable width between the flanges
  double cable_length = 50.0;      // [m] cable wound on the drum when stowed (payout 0)
  double counts_per_rev = 4096.0;  // [counts] encoder counts per motor revolution
  double gear_ratio = 20.0;        // [-] motor revolutions per drum revolution
};

// Returns an empty string when valid, otherwise a message naming the field and its allowed range.
std::string validateSpoolGeometry(const SpoolGeometry& geometry);

class SpoolKinematics {
 public:
  // Throws std::invalid_argument (message from validateSpoolGeometry) on a bad geometry.
  explicit SpoolKinematics(const SpoolGeometry& geometry);

  const SpoolGeometry& geometry() const { return geometry_; }
  int turnsPerLayer() const { return turns_per_layer_; }
  double countsPerDrumRev() const { return geometry_.counts_per_rev * geometry_.gear_ratio; }

  // [m] radius of the cable centre in layer `layer` (0 = innermost).
  double layerRadius(int layer) const;
  // [m] cable length wound on the drum after `turns` turns from the bare core.
  double woundLengthFromTurns(double turns) const;
  // Inverse of woundLengthFromTurns.
  double turnsFromWoundLength(double length) const;

  // Encoder counts are counted from the stowed position (0) and increase while paying out.
  double payoutFromCounts(double counts) const;  // [m]
  double countsFromPayout(double payout) const;  // [counts], fractional
  int64_t countsFromPayoutRounded(double payout) const;

  // [m] radius at which the cable leaves the drum at this payout (outer wound turn).
  double effectiveRadius(double payout) const;
  // Layer index (0 = innermost) the cable leaves from at this payout.
  int layerAtPayout(double payout) const;
  // [m/s] cable speed for an encoder rate [counts/s] at this payout, and the inverse.
  double payoutRateFromCountRate(double count_rate, double payout) const;
  double countRateFromPayoutRate(double payout_rate, double payout) const;
  // [m/s] the cable speed reachable at this payout with the motor at `max_count_rate` [counts/s].
  double cableSpeedLimit(double max_count_rate, double payout) const;

 private:
  double layerLength(int layer) const;     // [m] length of one full layer
  double lengthOfFullLayers(int n) const;  // [m] length of layers 0..n-1

  SpoolGeometry geometry_;
  int turns_per_layer_ = 1;
  double stowed_turns_ = 0.0;  // turns on the drum when the whole cable is wound
};

}  // namespace endurance_sonde
