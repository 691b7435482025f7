#include "endurance_sonde/profile_binner.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace endurance_sonde {
const char* instrumentName(size_t instrument) {
  static const char* const kNames[kInstrumentCount] = {
      "conductivity", "temperature", "pressure", "ph",           "orp",
      "chlorophyll",  "turbidity",   "cdom",     "ambient_light"};
  return instrument < kInstrumentCount ? kNames[instrument] : "unknown";
}

const char* instrumentUnits(size_t instrument) {
  static const char* const kUnits[kInstrumentCount] = {
      "S m-1", "degree_Celsius", "Pa", "1", "V", "ug L-1", "NTU", "ppb", "umol m-2 s-1"};
  return instrument < kInstrumentCount ? kUnits[instrument] : "1";
}

ProfileBinner::ProfileBinner(double bin_size) : bin_size_(bin_size) {
  if (!(std::isfinite(bin_size) && bin_size >= 0.01 && bin_size <= 10.0)) {
    std::ostringstream os;
    os << "bin_size = " << bin_size << " m outside the allowed range [0.01, 10] m";
    throw std::invalid_argument(os.str());
  }
}

void ProfileBinner::clear() { samples_.clear(); }

bool ProfileBinner::add(const SondeSampleData& sample) {
  if (!std::isfinite(sample.depth) || !std::isfinite(sample.stamp)) return false;
  samples_.push_back(sample);
  return true;
}

long ProfileBinner::binIndex(double depth) const {
  // The tiny offset keeps a depth that is an exact multiple (0.3 / 0.1 = 2.9999...) in its bin.
  return static_cast<long>(std::floor(depth / bin_size_ + 1e-9));
}

std::vector<ProfileBin> ProfileBinner::bins() const {
  std::vector<ProfileBin> out;
  if (samples_.empty()) return out;
  long lo = binIndex(samples_.front().depth);
  long hi = lo;
  for (const SondeSampleData& s : samples_) {
    lo = std::min(lo, binIndex(s.depth));
    hi = std::max(hi, binIndex(s.depth));
  }
  out.resize(static_cast<size_t>(hi - lo + 1));
  // Welford accumulators per bin and instrument: numerically stable for long casts.
  std::vector<std::array<double, kInstrumentCount>> m2(out.size());
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].depth_min = static_cast<double>(lo + static_cast<long>(i)) * bin_size_;
    out[i].depth_max = out[i].depth_min + bin_size_;
    m2[i].fill(0.0);
  }
  for (const SondeSampleData& s : samples_) {
    const size_t i = static_cast<size_t>(binIndex(s.depth) - lo);
    ProfileBin& bin = out[i];
    ++bin.samples;
    for (size_t k = 0; k < kInstrumentCount; ++k) {
      const double x = s.values[k];
      if (!std::isfinite(x)) continue;
      const unsigned n = ++bin.count[k];
      const double delta = x - bin.mean[k];
      bin.mean[k] += delta / n;
      m2[i][k] += delta * (x - bin.mean[k]);
    }
  }
  for (size_t i = 0; i < out.size(); ++i) {
    for (size_t k = 0; k < kInstrumentCount; ++k) {
      const unsigned n = out[i].count[k];
      out[i].stddev[k] = n > 1 ? std::sqrt(m2[i][k] / (n - 1)) : 0.0;
      if (n == 0) out[i].mean[k] = std::nan("");
    }
  }
  return out;
}

double ProfileBinner::filledFraction(double depth_from, double depth_to) const {
  const double top = std::min(depth_from, depth_to);
  const double bottom = std::max(depth_from, depth_to);
  const long lo = binIndex(top);
  const long hi = binIndex(bottom);
  std::vector<bool> filled(static_cast<size_t>(hi - lo + 1), false);
  for (const SondeSampleData& s : samples_) {
    const long i = binIndex(s.depth);
    if (i >= lo && i <= hi) filled[static_cast<size_t>(i - lo)] = true;
  }
  return static_cast<double>(std::count(filled.begin(), filled.end(), true)) /
         static_cast<double>(filled.size());
}

}  // namespace endurance_sonde
