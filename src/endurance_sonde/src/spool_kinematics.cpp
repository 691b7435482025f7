#include "endurance_sonde/spool_kinematics.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace endurance_sonde {
namespace {
constexpr double kTwoPi = 2.0 * M_PI;

std::string rangeError(const char* field, double value, const char* range) {
  std::ostringstream os;
  os << "spool geometry field '" << field << "' = " << value << " is outside the allowed range "
     << range;
  return os.str();
}
}  // namespace

std::string validateSpoolGeometry(const SpoolGeometry& g) {
  if (!(std::isfinite(g.drum_radius) && g.drum_radius > 0.0 && g.drum_radius <= 2.0))
    return rangeError("drum_radius", g.drum_radius, "(0, 2] m");
  if (!(std::isfinite(g.cable_diameter) && g.cable_diameter > 0.0 && g.cable_diameter <= 0.1))
    return rangeError("cable_diameter", g.cable_diameter, "(0, 0.1] m");
  if (!(std::isfinite(g.layer_pitch) && g.layer_pitch > 0.0 && g.layer_pitch <= g.cable_diameter))
    return rangeError("layer_pitch", g.layer_pitch, "(0, cable_diameter] m");
  if (!(std::isfinite(g.drum_width) && g.drum_width >= g.cable_diameter && g.drum_width <= 10.0))
    return rangeError("drum_width", g.drum_width, "[cable_diameter, 10] m");
  if (!(std::isfinite(g.cable_length) && g.cable_length > 0.0 && g.cable_length <= 10000.0))
    return rangeError("cable_length", g.cable_length, "(0, 10000] m");
  if (!(std::isfinite(g.counts_per_rev) && g.counts_per_rev >= 1.0 && g.counts_per_rev <= 1e9))
    return rangeError("counts_per_rev", g.counts_per_rev, "[1, 1e9] counts");
  if (!(std::isfinite(g.gear_ratio) && g.gear_ratio > 0.0 && g.gear_ratio <= 1e4))
    return rangeError("gear_ratio", g.gear_ratio, "(0, 1e4]");
  return "";
}

SpoolKinematics::SpoolKinematics(const SpoolGeometry& geometry) : geometry_(geometry) {
  const std::string error = validateSpoolGeometry(geometry_);
  if (!error.empty()) throw std::invalid_argument(error);
  // A small epsilon keeps an exact multiple (0.1 / 0.004 = 24.999...) from losing a turn.
  turns_per_layer_ = std::max(
      1, static_cast<int>(std::floor(geometry_.drum_width / geometry_.cable_diameter + 1e-9)));
  stowed_turns_ = turnsFromWoundLength(geometry_.cable_length);
}

double SpoolKinematics::layerRadius(int layer) const {
  return geometry_.drum_radius + 0.5 * geometry_.cable_diameter + layer * geometry_.layer_pitch;
}

double SpoolKinematics::layerLength(int layer) const {
  return turns_per_layer_ * kTwoPi * layerRadius(layer);
}

double SpoolKinematics::lengthOfFullLayers(int n) const {
  // Sum of an arithmetic series of radii: n * r_0 + pitch * n (n - 1) / 2.
  return turns_per_layer_ * kTwoPi *
         (n * layerRadius(0) + geometry_.layer_pitch * 0.5 * static_cast<double>(n) * (n - 1));
}

double SpoolKinematics::woundLengthFromTurns(double turns) const {
  if (turns <= 0.0) return turns * kTwoPi * layerRadius(0);
  const int full = static_cast<int>(std::floor(turns / turns_per_layer_));
  const double rest = turns - static_cast<double>(full) * turns_per_layer_;
  return lengthOfFullLayers(full) + rest * kTwoPi * layerRadius(full);
}

double SpoolKinematics::turnsFromWoundLength(double length) const {
  if (length <= 0.0) return length / (kTwoPi * layerRadius(0));
  // Closed-form estimate of the number of full layers, then a local correction against rounding.
  const double a = 0.5 * geometry_.layer_pitch;
  const double b = layerRadius(0) - 0.5 * geometry_.layer_pitch;
  const double c = -length / (turns_per_layer_ * kTwoPi);
  int full = static_cast<int>(std::floor((-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a)));
  full = std::max(full, 0);
  while (full > 0 && lengthOfFullLayers(full) > length) --full;
  while (lengthOfFullLayers(full + 1) <= length) ++full;
  return static_cast<double>(full) * turns_per_layer_ +
         (length - lengthOfFullLayers(full)) / (kTwoPi * layerRadius(full));
}

double SpoolKinematics::payoutFromCounts(double counts) const {
  const double turns_on_drum = stowed_turns_ - counts / countsPerDrumRev();
  return geometry_.cable_length - woundLengthFromTurns(turns_on_drum);
}

double SpoolKinematics::countsFromPayout(double payout) const {
  const double turns_on_drum = turnsFromWoundLength(geometry_.cable_length - payout);
  return (stowed_turns_ - turns_on_drum) * countsPerDrumRev();
}

int64_t SpoolKinematics::countsFromPayoutRounded(double payout) const {
  return static_cast<int64_t>(std::llround(countsFromPayout(payout)));
}

int SpoolKinematics::layerAtPayout(double payout) const {
  const double turns = turnsFromWoundLength(geometry_.cable_length - payout);
  if (turns <= 0.0) return 0;
  // The turn being unwound is the last one laid: a turn count exactly on a layer boundary
  // belongs to the layer below.
  const double t = std::nextafter(turns, 0.0);
  return static_cast<int>(std::floor(t / turns_per_layer_));
}

double SpoolKinematics::effectiveRadius(double payout) const {
  return layerRadius(layerAtPayout(payout));
}

double SpoolKinematics::payoutRateFromCountRate(double count_rate, double payout) const {
  return count_rate / countsPerDrumRev() * kTwoPi * effectiveRadius(payout);
}

double SpoolKinematics::countRateFromPayoutRate(double payout_rate, double payout) const {
  return payout_rate / (kTwoPi * effectiveRadius(payout)) * countsPerDrumRev();
}

double SpoolKinematics::cableSpeedLimit(double max_count_rate, double payout) const {
  return payoutRateFromCountRate(std::fabs(max_count_rate), payout);
}

}  // namespace endurance_sonde
