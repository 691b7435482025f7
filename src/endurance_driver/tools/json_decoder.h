// Protocol-independent front end of the endurance_decode tool: bytes in, one JSON object per
// decoded message out (SI units, field names as in the endurance_msgs / sensor_msgs message
// the driver publishes). ROS-free; the tool's own library (endurance_decode_json), not part of
// endurance_driver_core, so the driver core does not depend on a JSON library.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "endurance_driver/protocol/parser_stats.h"

namespace endurance_driver {
namespace protocol {

struct DecoderOptions {
  std::string paro_unit = "psi";  ///< unit of Digiquartz replies that print none (UN setting)
  std::string sonde_columns =
      "time:hh:mm:ss,depth:m,conductivity:S/m,temperature:degC,pressure:Pa,ph:pH,orp:V,"
      "chlorophyll:ug/L,turbidity:NTU,cdom:ppb,ambient_light:umol/m2/s";
  char sonde_delimiter = ',';
  bool sonde_hydrolab = false;
  double pa500_min_range = 0.1;   ///< [m]
  double pa500_max_range = 50.0;  ///< [m]
};

class JsonDecoder {
 public:
  virtual ~JsonDecoder() = default;
  /// Decodes bytes, writing one JSON line per message to `out`.
  virtual void feed(const std::uint8_t* data, std::size_t n, std::ostream& out) = 0;
  /// End of stream (counts a torn final frame).
  virtual void finish(std::ostream& out) = 0;
  virtual const ParserStats& stats() const = 0;
};

/// Names accepted by makeJsonDecoder().
const std::vector<std::string>& protocolNames();

/// Throws std::invalid_argument for an unknown protocol or bad options (message names them).
std::unique_ptr<JsonDecoder> makeJsonDecoder(const std::string& protocol,
                                             const DecoderOptions& options);

/// The tool's number and string text: %.15g (NaN/inf -> null); '"' and '\\' escaped, every
/// byte outside printable ASCII as \u00XX.
std::string jsonNumber(double v);
std::string jsonString(const std::string& s);

}  // namespace protocol
}  // namespace endurance_driver
