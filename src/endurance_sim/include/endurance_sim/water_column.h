#pragma once

#include <string>
#include <vector>

namespace endurance_sim {

// Water properties at one depth: what the sonde's nine instruments would read, plus derived
// quantities the other sensor models need.
struct WaterProperties {
  double depth = 0.0;         // [m] below the water line
  double temperature = 0.0;   // [degC] ITS-90
  double salinity = 0.0;      // [PSU] practical salinity
  double conductivity = 0.0;  // [S/m] in situ
  double ph = 0.0;            // [-]
  double orp = 0.0;           // [mV] oxidation-reduction potential
  double chlorophyll = 0.0;   // [ug/L]
  double turbidity = 0.0;     // [NTU]
  double cdom = 0.0;          // [ppb quinine sulphate equivalent]
  double par = 0.0;           // [umol photons / m^2 / s] ambient light
  double density = 0.0;       // [kg/m^3] in situ
  double pressure = 0.0;      // [Pa] absolute (atmosphere + water column)
  double sound_speed = 0.0;   // [m/s]
};

// Depth profiles of the water column, read from a CSV file (comment lines start with '#', then a
// header naming the columns, then one row per depth, depths strictly increasing). Properties are
// linear between rows and held constant beyond the first and last rows.
class WaterColumn {
 public:
  static constexpr double kAtmosphere = 101325.0;  // [Pa]

  // Throws ConfigError naming the file, the column/row and the expected form.
  static WaterColumn load(const std::string& path, double gravity);

  WaterProperties at(double depth) const;

  double maxDepth() const { return rows_.back().depth; }

  // Density of water [kg/m^3] from the one-atmosphere UNESCO EOS-80 polynomial (Millero & Poisson
  // 1981); used beyond its 42 PSU range for the brine, where it stays monotonic and gives
  // ~1.11 g/cm^3 at 145 PSU, close to what is measured in Lake Bonney's bottom water.
  static double density(double temperature, double salinity);
  // Sound speed [m/s], Medwin (1975) simple formula; extrapolated for brine.
  static double soundSpeed(double temperature, double salinity, double depth);

 private:
  WaterColumn(std::vector<WaterProperties> rows, double gravity);
  std::vector<WaterProperties> rows_;
  double gravity_;  // [m/s^2]
};

}  // namespace endurance_sim
