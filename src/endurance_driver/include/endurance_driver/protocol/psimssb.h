// Kongsberg (Simrad) HiPAP/HPR USBL position telegram $PSIMSSB, NMEA 0183 framing.
//
// Implements Kongsberg "HiPAP/HPR NMEA 0183 telegram $PSIMSSB", doc 850-160045, section
// "$PSIMSSB - position of a transponder":
//   $PSIMSSB,hhmmss.ss,TpCode,Status,ErrorCode,CoordSys,Orientation,Filter,X,Y,Depth,
//            ExpectedAccuracy,AddInfo,Add1,Add2*hh<CR><LF>
//   Status A = OK, V = not OK; CoordSys C = Cartesian [m], P = polar, U = UTM, R = radians;
//   Orientation H = vessel heading up, N = north, E = east; Filter M = measured, F = filtered,
//   P = predicted; AddInfo N = none, C = compass, I = inclinometer, D = depth, T = time.
// For Cartesian heading-up fixes X is positive to starboard, Y positive forward and Depth
// positive down, all in metres, relative to the transducer (the manual's convention).
// Checksum: NMEA 0183 (IEC 61162-1) section 5.3, XOR of all characters between '$' and '*'.
// The UTC time of day is the instrument's time of validity of the fix.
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
namespace psimssb {

struct UsblFix {
  bool has_time = false;
  double utc_time_of_day = 0.0;  ///< [s] since 00:00 UTC of the (unsent) date
  std::string transponder;       ///< e.g. "B42"
  bool status_ok = false;        ///< Status == 'A'
  std::string error_code;        ///< empty when none
  char coord_system = 'C';
  char orientation = 'H';
  char filter = 'M';
  double x = 0.0;                  ///< [m] (or rad for 'R'), starboard/east
  double y = 0.0;                  ///< [m], forward/north
  double depth = 0.0;              ///< [m], positive down
  double expected_accuracy = 0.0;  ///< [m], NaN when empty
  char add_info = 'N';             ///< 'N' also when empty
  double add1 = 0.0;               ///< NaN when empty
  double add2 = 0.0;               ///< NaN when empty
  /// Position in a FLU body frame (x forward, y left, z up) for Cartesian heading-up fixes.
  void toFlu(double* fwd, double* left, double* up) const;
};

class PsimssbParser {
 public:
  void feed(const std::uint8_t* data, std::size_t n, std::vector<UsblFix>& out);
  void finish() { framer_.finish(stats_); }
  const ParserStats& stats() const { return stats_; }

  /// Parses a full sentence without CR/LF; `checksum_bad` is set when only the checksum fails.
  static std::optional<UsblFix> parseSentence(std::string_view line, bool* checksum_bad);

 private:
  LineFramer framer_{'$', 120};  // NMEA 0183 limits a sentence to 82 characters; slack for Add
  ParserStats stats_;
};

/// Unix time [s] of a UTC time of day [s], taking the day that puts it nearest `reference`
/// [s since epoch] (the host's arrival time); the sentence carries no date.
double resolveTimeOfDay(double time_of_day, double reference);

/// Formats a sentence with checksum and CR LF (empty numeric fields for NaN values).
std::string encode(const UsblFix& fix);

}  // namespace psimssb
}  // namespace protocol
}  // namespace endurance_driver
