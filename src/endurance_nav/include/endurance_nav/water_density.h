// Water density and the pressure -> depth conversion through a stratified water column.
//
// A lake under ice with a fresh lens above a brine (West Lake Bonney: ~1000 kg/m^3 above the
// halocline at ~12 m, much denser below) cannot use the 1025 kg/m^3 of a sea-water depth formula.
// Depth is obtained by integrating the hydrostatic equation dp/dz = rho(z) g from the water line
// (the free surface in the melt hole, at the configured surface pressure) downwards, then
// inverting the tabulated p(depth).
//
// Density either comes from a configured density profile (piecewise linear in depth) or from a
// temperature/salinity profile through the UNESCO 1983 equation of state (EOS-80, Fofonoff &
// Millard, UNESCO technical papers in marine science 44), including its secant bulk modulus
// pressure term. EOS-80 is specified for S in [0, 42] PSU and T in [-2, 40] degC; for the brines of
// Dry Valley lakes (S > 42) use a measured density profile instead.
#pragma once

#include <string>
#include <vector>

namespace endurance_nav {

/// UNESCO 1983 (EOS-80) density [kg/m^3] from practical salinity [PSU], temperature [degC] and
/// sea pressure (absolute minus atmospheric) [dbar].
double densityUnesco(double salinity, double temperature, double sea_pressure_dbar);

struct DensityPoint {
  double depth = 0.0;    // [m] below the water line
  double density = 0.0;  // [kg/m^3]
};

struct TemperatureSalinityPoint {
  double depth = 0.0;        // [m] below the water line
  double temperature = 0.0;  // [degC]
  double salinity = 0.0;     // [PSU]
};

/// Reads depth/temperature/salinity columns (header names `depth_m`, `temperature_C`,
/// `salinity_PSU`; '#' comment lines skipped) from a CSV file. False with *error naming the
/// problem (missing column, bad number with its line).
bool readTemperatureSalinityCsv(const std::string& path,
                                std::vector<TemperatureSalinityPoint>* profile, std::string* error);

class WaterColumn {
 public:
  /// Uniform density column (also the default: fresh water at 1000 kg/m^3).
  explicit WaterColumn(double density = 1000.0, double gravity = 9.80665,
                       double surface_pressure = 101325.0, double max_depth = 200.0);

  /// Piecewise-linear density profile (depths strictly increasing, densities in [900, 1400]).
  /// Throws std::invalid_argument naming the offending field.
  static WaterColumn fromDensityProfile(const std::vector<DensityPoint>& profile, double gravity,
                                        double surface_pressure, double max_depth = 200.0);

  /// Temperature/salinity profile through EOS-80. With `extrapolate_salinity` salinities up to
  /// 250 PSU and temperatures down to -10 degC are accepted and EOS-80 is extrapolated beyond its
  /// 42 PSU / -2 degC range (an approximation for Dry Valley brines; a measured density profile is
  /// better where one exists).
  static WaterColumn fromTemperatureSalinity(const std::vector<TemperatureSalinityPoint>& profile,
                                             double gravity, double surface_pressure,
                                             double max_depth = 200.0,
                                             bool extrapolate_salinity = false);

  /// [m] depth below the water line for an absolute pressure [Pa]; negative above the water line.
  double depthFromPressure(double absolute_pressure) const;
  /// [Pa] absolute pressure at a depth [m].
  double pressureAtDepth(double depth) const;
  /// [kg/m^3] at a depth [m].
  double densityAt(double depth) const;
  /// [Pa/m] local dp/d(depth), for converting pressure noise into depth noise.
  double pressureGradientAt(double depth) const { return densityAt(depth) * gravity_; }

  double surfacePressure() const { return surface_pressure_; }
  double gravity() const { return gravity_; }

 private:
  void buildTable(const std::vector<double>& density_at_node);

  double gravity_;                // [m/s^2]
  double surface_pressure_;       // [Pa]
  double step_;                   // [m] table spacing
  std::vector<double> density_;   // [kg/m^3] at node i (depth i * step_)
  std::vector<double> pressure_;  // [Pa] absolute at node i
};

}  // namespace endurance_nav
