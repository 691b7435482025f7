// Multi-parameter water-quality sonde, ASCII record lines with a configurable column order.
//
// The sonde (nine instruments: conductivity, temperature, pressure, pH, ORP, chlorophyll,
// turbidity, CDOM, ambient light, plus depth) prints one record per line, fields separated by
// a delimiter, in the order set up in the logger. This follows the "real-time data output"
// chapter of multi-parameter sonde manuals (Hydrolab "DataSonde 5 / MiniSonde User Manual",
// section "Data output and logging": one record per line, parameters in the order of the
// parameter setup, units as configured; Hydrolab logger files additionally carry "Date
// (MMDDYY) : ..." lines and end records with '&').
//
// Precise format: fields = split(line, delimiter) (delimiter ',' by default, or runs of blanks
// when the delimiter is ' '), exactly one field per configured column; a field "N/A", "nan",
// "NaN", "---" or empty is a missing value (NaN); any other field must be a number (or a
// date/time in the column's format). A line with the wrong field count or an unparsable field
// is rejected and counted as malformed. No checksum is defined by the protocol.
//
// Column spec string: comma-separated "name[:unit]" tokens, e.g.
//   "date:mmddyy,time:hhmmss,temperature:degC,conductivity:mS/cm,depth:ft,skip"
// names and units (first unit is the default; values are converted to the output units):
//   date: mmddyy | yyyy-mm-dd          time: hhmmss | hh:mm:ss       unix_time: s
//   conductivity, specific_conductance: S/m | mS/cm | uS/cm   -> [S/m]
//   temperature: degC | degF | K  -> [degC]    pressure: Pa | kPa | dbar | psi -> [Pa]
//   ph: pH      orp: mV | V -> [V]     chlorophyll: ug/L     turbidity: NTU     cdom: ppb
//   ambient_light: umol/m2/s          depth: m | ft -> [m]   salinity: psu | ppt
//   do_saturation: percent            do_concentration: mg/L  battery: V     skip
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
namespace sonde {

enum class Quantity {
  kSkip,
  kDate,
  kTime,
  kUnixTime,
  kConductivity,
  kSpecificConductance,
  kTemperature,
  kPressure,
  kPh,
  kOrp,
  kChlorophyll,
  kTurbidity,
  kCdom,
  kAmbientLight,
  kDepth,
  kSalinity,
  kDoSaturation,
  kDoConcentration,
  kBattery
};

struct Column {
  Quantity quantity = Quantity::kSkip;
  std::string name;    ///< as in the spec
  std::string unit;    ///< as in the spec (or the default)
  double scale = 1.0;  ///< output = value * scale + offset
  double offset = 0.0;
};

struct SondeFormat {
  std::vector<Column> columns;
  char delimiter = ',';           ///< ' ' means runs of blanks (spaces/tabs)
  bool hydrolab_dialect = false;  ///< strip a trailing '&', accept "Date (MMDDYY) : " lines
  /// Parses a column spec; throws std::invalid_argument naming the bad token and listing the
  /// accepted names/units.
  static SondeFormat fromSpec(std::string_view spec, char delimiter = ',',
                              bool hydrolab_dialect = false);
  std::string spec() const;
};

/// One record; every quantity NaN unless its column is configured and present.
struct SondeSample {
  bool has_time = false;
  double time = 0.0;            ///< [s] since Unix epoch, from the sonde's own clock (UTC assumed)
  double conductivity;          ///< [S/m]
  double specific_conductance;  ///< [S/m] at 25 degC
  double temperature;           ///< [degC]
  double pressure;              ///< [Pa]
  double ph;                    ///< [pH]
  double orp;                   ///< [V]
  double chlorophyll;           ///< [ug/L]
  double turbidity;             ///< [NTU]
  double cdom;                  ///< [ppb quinine sulfate equivalent]
  double ambient_light;         ///< [umol photons / m^2 / s]
  double depth;                 ///< [m]
  double salinity;              ///< [PSU]
  double do_saturation;         ///< [%]
  double do_concentration;      ///< [mg/L]
  double battery;               ///< [V]
  SondeSample();
  double* field(Quantity q);
  const double* field(Quantity q) const;
};

class SondeParser {
 public:
  explicit SondeParser(SondeFormat format);
  void feed(const std::uint8_t* data, std::size_t n, std::vector<SondeSample>& out);
  void finish() { framer_.finish(stats_); }
  const ParserStats& stats() const { return stats_; }
  const SondeFormat& format() const { return format_; }
  /// Parses one record line; nullopt when malformed. Updates the current date on a
  /// Hydrolab "Date (MMDDYY) : mmddyy" line (returns nullopt, `*date_line` = true).
  std::optional<SondeSample> parseLine(std::string_view line, bool* date_line);

 private:
  SondeFormat format_;
  LineFramer framer_{'\0', 512};
  ParserStats stats_;
  bool has_date_ = false;
  double date_ = 0.0;  // [s] Unix time of 00:00 of the current date (Hydrolab date lines)
};

/// One record line (with CR LF) in `format`'s column order and units.
std::string encode(const SondeSample& sample, const SondeFormat& format);

}  // namespace sonde
}  // namespace protocol
}  // namespace endurance_driver
