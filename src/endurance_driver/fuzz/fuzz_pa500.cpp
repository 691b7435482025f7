// libFuzzer target: PA500 range lines; every accepted range re-encodes to itself.
#include <vector>

#include "endurance_driver/protocol/pa500.h"
#include "fuzz_common.h"

namespace pa500 = endurance_driver::protocol::pa500;
using endurance_driver::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pa500::Pa500Parser parser;
  std::vector<pa500::RangeSample> out;
  endurance_driver::fuzz::feedChunked(
      data, size, [&](const std::uint8_t* p, std::size_t n) { parser.feed(p, n, out); });
  parser.finish();
  check(parser.stats().frames_ok == out.size());
  for (const auto& s : out) {
    check(s.range >= 0.0 && s.range <= 999.999);
    const std::string line = pa500::encode(s.range);
    const auto back = parser.parseToken(line.substr(0, pa500::kTokenLength));
    check(back.has_value() && back->range == s.range);
  }
  return 0;
}
