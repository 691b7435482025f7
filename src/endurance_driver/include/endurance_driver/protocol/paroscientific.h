// Paroscientific Digiquartz intelligent depth/pressure sensors, ASCII pressure replies.
//
// Implements the reply format of "Digiquartz Programming and Operations Manual, Doc. 8819-001"
// (Paroscientific, Inc.), section "Command and Response Format" and the commands P3 (sample and
// send one pressure) and P4 (continuously sample and send pressure), with the engineering
// units selected by the UN command (UN=1 psi, 2 hPa (mbar), 3 bar, 4 kPa, 5 MPa, 6 inHg,
// 7 mmHg, 8 mH2O) and, when the instrument is set to print them, the unit name appended.
//
// Precise line format accepted (one reply per line):
//   '*' <dest address: 2 digits> <source address: 2 digits> <value> [' ' <unit>] CR LF
// e.g. "*000114.6952\r\n" (host 00, sensor 01, 14.6952 in the configured unit) or
// "*0001101.3250 kPa\r\n". <value> is a signed decimal number; <unit> one of psi, hPa, mbar,
// bar, kPa, MPa, inHg, mmHg, mH2O, Pa (case-sensitive). A reply without a unit uses the
// parser's configured unit (the UN setting of the sensor). Output is in pascals.
// Commands (host -> sensor) are '*' <dest> <source=00> <command> CR LF, e.g. "*0100P4\r\n".
// The protocol carries no checksum and no instrument time.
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
namespace paro {

enum class Unit {
  kPsi = 1,
  kHpa = 2,
  kBar = 3,
  kKpa = 4,
  kMpa = 5,
  kInHg = 6,
  kMmHg = 7,
  kMH2O = 8,
  kPa = 100
};

/// Pascals per one `unit` (mH2O at 4 degC conventional density, inHg/mmHg at 0 degC).
double pascalsPer(Unit unit);
/// Parses a unit name as printed ("psi", "kPa", ...).
std::optional<Unit> unitFromName(std::string_view name);
const char* unitName(Unit unit);
/// UN command number to unit; nullopt outside 1..8.
std::optional<Unit> unitFromUnNumber(int un);

struct PressureSample {
  int destination = 0;  ///< address the reply is for (00 = host)
  int source = 0;       ///< sensor address (01..98)
  double value = 0.0;   ///< as printed, in `unit`
  Unit unit = Unit::kPsi;
  bool unit_in_line = false;  ///< true when the unit was printed in the reply
  double pressure = 0.0;      ///< [Pa], absolute as the sensor reports
};

class ParoParser {
 public:
  /// `default_unit`: unit assumed for replies without a unit name (the sensor's UN setting).
  /// `expected_source`: drop replies from another address (multi-drop bus); < 0 accepts any.
  explicit ParoParser(Unit default_unit = Unit::kPsi, int expected_source = -1);
  void feed(const std::uint8_t* data, std::size_t n, std::vector<PressureSample>& out);
  void finish() { framer_.finish(stats_); }
  const ParserStats& stats() const { return stats_; }

  /// Parses one line (without CR/LF); nullopt when malformed.
  std::optional<PressureSample> parseLine(std::string_view line) const;

 private:
  Unit default_unit_;
  int expected_source_;
  LineFramer framer_;
  ParserStats stats_;
};

/// "*ddss<value>[ unit]\r\n" as the sensor sends it; `precision` digits after the point.
std::string encodeReply(const PressureSample& sample, int precision, bool with_unit);
/// "*dd00<command>\r\n", e.g. encodeCommand(1, "P4").
std::string encodeCommand(int destination, std::string_view command);

}  // namespace paro
}  // namespace protocol
}  // namespace endurance_driver
