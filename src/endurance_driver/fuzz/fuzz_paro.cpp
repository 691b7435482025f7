// libFuzzer target: Digiquartz line parser; accepted replies round-trip through the encoder.
#include <cmath>
#include <vector>

#include "endurance_driver/protocol/paroscientific.h"
#include "fuzz_common.h"

namespace paro = endurance_driver::protocol::paro;
using endurance_driver::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  paro::ParoParser parser(paro::Unit::kPsi);
  std::vector<paro::PressureSample> out;
  endurance_driver::fuzz::feedChunked(
      data, size, [&](const std::uint8_t* p, std::size_t n) { parser.feed(p, n, out); });
  parser.finish();
  check(parser.stats().frames_ok == out.size());
  for (const auto& s : out) {
    check(std::isfinite(s.pressure));
    const std::string line = paro::encodeReply(s, 6, s.unit_in_line);
    paro::ParoParser again(paro::Unit::kPsi);
    std::vector<paro::PressureSample> out2;
    again.feed(reinterpret_cast<const std::uint8_t*>(line.data()), line.size(), out2);
    check(out2.size() == 1 || std::fabs(s.value) >= 1e15);  // %f of huge values is long
  }
  return 0;
}
