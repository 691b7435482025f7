#include "endurance_driver/clock_mapper.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace endurance_driver {

ClockMapper::ClockMapper(double window, double reset_threshold)
    : window_length_(window), reset_threshold_(reset_threshold) {
  if (!(window > 0.0 && window <= 3600.0)) {
    throw std::invalid_argument("clock window must be in (0, 3600] s, got " +
                                std::to_string(window));
  }
  if (!(reset_threshold > 0.0)) {
    throw std::invalid_argument("clock reset threshold must be > 0 s, got " +
                                std::to_string(reset_threshold));
  }
}

double ClockMapper::map(double instrument, double arrival) {
  if (!std::isfinite(instrument) || !std::isfinite(arrival)) {
    return arrival;
  }
  const double apparent = arrival - instrument;  // offset + this sample's delay (>= offset)
  // A sample can only arrive after it was taken: an apparent offset well below the estimate, or
  // one far above it for longer than any delay, means the instrument clock jumped.
  if (started_ && std::abs(apparent - offset_) > reset_threshold_) {
    window_.clear();
    ++resets_;
  }
  started_ = true;
  while (!window_.empty() && window_.back().second >= apparent) {
    window_.pop_back();
  }
  window_.emplace_back(arrival, apparent);
  while (window_.size() > 1 && window_.front().first < arrival - window_length_) {
    window_.pop_front();
  }
  offset_ = window_.front().second;
  return instrument + offset_;
}

}  // namespace endurance_driver
