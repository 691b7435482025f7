// Tritech PA500-style echo-sounder altimeter, ASCII range output.
//
// Implements the default ASCII output of the Tritech "PA500 / PA200 Precision Altimeter
// Product Manual" (document 0330-SOM-00002), section "Output data format", with the unit set
// to metres. Precise line format accepted (this is the whole definition used here):
//   <d><d><d> '.' <d><d><d> 'm' CR LF          e.g. "012.345m\r\n"  (12.345 m)
// exactly three integer digits, three decimals, lower-case 'm'. The altimeter prints
// "000.000m" when it received no echo; that, and any range outside [min_range, max_range]
// (the transducer's usable window, 0.1-50 m for the PA500 at 500 kHz by default), is
// reported as a no-return sample (valid == false) rather than as a range.
// Garbage glued in front of a valid range on the same line is discarded and counted, since
// the fixed-width token is unambiguous. No checksum, no instrument time.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "endurance_driver/protocol/line_framer.h"
#include "endurance_driver/protocol/parser_stats.h"

namespace endurance_driver {
namespace protocol {
namespace pa500 {

constexpr std::size_t kTokenLength = 8;  // "ddd.dddm"

struct RangeSample {
  double range = 0.0;  ///< [m] as printed (0 for no echo)
  bool valid = false;  ///< false: no return / out of the usable window
};

class Pa500Parser {
 public:
  /// Usable window [m]; replies outside it are no-return. Throws std::invalid_argument unless
  /// 0 <= min_range < max_range <= 999.999.
  explicit Pa500Parser(double min_range = 0.1, double max_range = 50.0);
  void feed(const std::uint8_t* data, std::size_t n, std::vector<RangeSample>& out);
  void finish() { framer_.finish(stats_); }
  const ParserStats& stats() const { return stats_; }
  std::uint64_t noReturns() const { return no_returns_; }

  /// Parses exactly one "ddd.dddm" token.
  std::optional<RangeSample> parseToken(std::string_view token) const;

 private:
  double min_range_;
  double max_range_;
  LineFramer framer_{'\0', 64};
  ParserStats stats_;
  std::uint64_t no_returns_ = 0;
};

/// "ddd.dddm\r\n"; ranges are clamped to [0, 999.999]; NaN/no-return prints "000.000m".
std::string encode(double range_m);

}  // namespace pa500
}  // namespace protocol
}  // namespace endurance_driver
