// libFuzzer target: $PSIMSSB sentence parser; accepted fixes re-encode to valid sentences.
#include <vector>

#include "endurance_driver/protocol/psimssb.h"
#include "fuzz_common.h"

namespace psimssb = endurance_driver::protocol::psimssb;
using endurance_driver::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  psimssb::PsimssbParser parser;
  std::vector<psimssb::UsblFix> out;
  endurance_driver::fuzz::feedChunked(
      data, size, [&](const std::uint8_t* p, std::size_t n) { parser.feed(p, n, out); });
  parser.finish();
  check(parser.stats().frames_ok == out.size());
  for (const auto& f : out) {
    const std::string line = psimssb::encode(f);
    bool bad = true;
    const auto back = psimssb::PsimssbParser::parseSentence(line.substr(0, line.size() - 2), &bad);
    check(!bad);
    // Only values that print within the sentence length limit must come back.
    if (line.size() <= 118) {
      check(back.has_value());
      check(back->transponder == f.transponder);
      check(back->status_ok == f.status_ok);
    }
  }
  return 0;
}
