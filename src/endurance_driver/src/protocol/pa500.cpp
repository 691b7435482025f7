#include "endurance_driver/protocol/pa500.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace endurance_driver {
namespace protocol {
namespace pa500 {

Pa500Parser::Pa500Parser(double min_range, double max_range)
    : min_range_(min_range), max_range_(max_range) {
  if (!(min_range >= 0.0 && min_range < max_range && max_range <= 999.999)) {
    throw std::invalid_argument(
        "pa500: min_range/max_range must satisfy 0 <= min_range < max_range <= 999.999 m");
  }
}

std::optional<RangeSample> Pa500Parser::parseToken(std::string_view t) const {
  if (t.size() != kTokenLength || t[3] != '.' || t[7] != 'm') {
    return std::nullopt;
  }
  int milli = 0;
  for (int i : {0, 1, 2, 4, 5, 6}) {
    if (t[i] < '0' || t[i] > '9') {
      return std::nullopt;
    }
    milli = milli * 10 + (t[i] - '0');
  }
  RangeSample s;
  s.range = milli / 1000.0;
  s.valid = milli != 0 && s.range >= min_range_ && s.range <= max_range_;
  return s;
}

void Pa500Parser::feed(const std::uint8_t* data, std::size_t n, std::vector<RangeSample>& out) {
  framer_.feed(data, n, stats_, [this, &out](std::string_view line) {
    std::optional<RangeSample> s;
    if (line.size() >= kTokenLength) {
      s = parseToken(line.substr(line.size() - kTokenLength));
    }
    if (!s) {
      ++stats_.malformed;
      stats_.bytes_discarded += line.size();
      return;
    }
    if (line.size() > kTokenLength) {
      ++stats_.resyncs;
      stats_.bytes_discarded += line.size() - kTokenLength;
    }
    ++stats_.frames_ok;
    if (!s->valid) {
      ++no_returns_;
    }
    out.push_back(*s);
  });
}

std::string encode(double range_m) {
  double r = std::isfinite(range_m) ? range_m : 0.0;
  r = std::min(std::max(r, 0.0), 999.999);
  const long milli = std::lround(r * 1000.0);
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%03ld.%03ldm\r\n", milli / 1000, milli % 1000);
  return buf;
}

}  // namespace pa500
}  // namespace protocol
}  // namespace endurance_driver
