// libFuzzer target: sonde record lines in two configurations (CSV with all nine instruments,
// Hydrolab whitespace dialect with date lines). Also fuzzes the column-spec parser.
#include <stdexcept>
#include <string>
#include <vector>

#include "endurance_driver/protocol/sonde.h"
#include "fuzz_common.h"

namespace sonde = endurance_driver::protocol::sonde;
using endurance_driver::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sonde::SondeFormat csv = sonde::SondeFormat::fromSpec(
      "date:yyyy-mm-dd,time:hh:mm:ss,depth:m,conductivity:mS/cm,temperature:degC,pressure:dbar,"
      "ph,orp:mV,chlorophyll,turbidity,cdom,ambient_light");
  static const sonde::SondeFormat hydrolab = sonde::SondeFormat::fromSpec(
      "date:mmddyy,time:hhmmss,temperature,specific_conductance:mS/cm,salinity,do_saturation,"
      "orp:mV,depth:ft,battery",
      ' ', true);
  for (const auto* fmt : {&csv, &hydrolab}) {
    sonde::SondeParser parser(*fmt);
    std::vector<sonde::SondeSample> out;
    endurance_driver::fuzz::feedChunked(
        data, size, [&](const std::uint8_t* p, std::size_t n) { parser.feed(p, n, out); });
    parser.finish();
    check(parser.stats().frames_ok == out.size());
    for (const auto& s : out) {
      sonde::SondeParser again(*fmt);
      std::vector<sonde::SondeSample> out2;
      const std::string line = sonde::encode(s, *fmt);
      again.feed(reinterpret_cast<const std::uint8_t*>(line.data()), line.size(), out2);
    }
  }
  try {
    sonde::SondeFormat::fromSpec(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::invalid_argument&) {
    // expected for most inputs
  }
  return 0;
}
