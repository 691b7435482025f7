// Keeps every sonde sample of a cast and bins them by depth: per bin and per instrument the mean,
// standard deviation and count. A missing instrument value (NaN) only lowers that instrument's
// count. Bins are aligned on multiples of the bin size from the water line so casts line up.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace endurance_sonde {
constexpr size_t kInstrumentCount = 9;
enum Instrument : size_t {
  CONDUCTIVITY = 0,  // [S/m]
  TEMPERATURE,       // [degC]
  PRESSURE,          // [Pa] gauge
  PH,                // [-]
  ORP,               // [V]
  CHLOROPHYLL,       // [ug/l]
  TURBIDITY,         // [NTU]
  CDOM,              // [ppb QSE]
  AMBIENT_LIGHT      // [umol photons/m^2/s] (PAR)
};
const char* instrumentName(size_t instrument);
const char* instrumentUnits(size_t instrument);

struct SondeSampleData {
  double stamp = 0.0;  // [s] time of validity
  double depth = 0.0;  // [m] from the sonde's pressure, positive down
  std::array<double, kInstrumentCount> values{};
};

struct ProfileBin {
  double depth_min = 0.0;  // [m] top of the bin
  double depth_max = 0.0;  // [m] bottom of the bin
  std::array<double, kInstrumentCount> mean{};
  std::array<double, kInstrumentCount> stddev{};  // sample standard deviation, 0 with one value
  std::array<unsigned, kInstrumentCount> count{};
  unsigned samples = 0;  // samples whose depth fell in this bin
};

class ProfileBinner {
 public:
  // Throws std::invalid_argument for a bin size outside [0.01, 10] m.
  explicit ProfileBinner(double bin_size = 0.1);

  void clear();
  // Returns false (sample ignored) for a non-finite depth or stamp.
  bool add(const SondeSampleData& sample);
  const std::vector<SondeSampleData>& samples() const { return samples_; }
  double binSize() const { return bin_size_; }
  // Bins from the shallowest to the deepest sample, empty bins included (samples == 0).
  std::vector<ProfileBin> bins() const;
  // Fraction [0, 1] of the bins between the two depths that hold at least one sample.
  double filledFraction(double depth_from, double depth_to) const;

 private:
  long binIndex(double depth) const;

  double bin_size_;
  std::vector<SondeSampleData> samples_;
};

}  // namespace endurance_sonde
