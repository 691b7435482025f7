// libFuzzer target: PD0 framer + decoder, and the encoder on whatever was decoded.
#include <vector>

#include "endurance_driver/protocol/pd0.h"
#include "fuzz_common.h"

namespace pd0 = endurance_driver::protocol::pd0;
using endurance_driver::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pd0::Pd0Parser parser;
  std::vector<pd0::Ensemble> out;
  endurance_driver::fuzz::feedChunked(
      data, size, [&](const std::uint8_t* p, std::size_t n) { parser.feed(p, n, out); });
  parser.finish(out);
  check(parser.stats().frames_ok == out.size());
  // Direct decode of the raw input must never read out of bounds either.
  pd0::Ensemble e;
  pd0::decodeEnsemble(data, size, e, nullptr);
  for (const auto& ens : out) {
    const auto bytes = pd0::encodeEnsemble(ens);
    pd0::Pd0Parser again;
    std::vector<pd0::Ensemble> out2;
    again.feed(bytes.data(), bytes.size(), out2);
    check(out2.size() == 1);
    check(out2[0].variable.ensemble_number == ens.variable.ensemble_number);
    check(out2[0].has_bottom_track == ens.has_bottom_track);
  }
  return 0;
}
