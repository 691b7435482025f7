// libFuzzer target: MIP framer + decoder. Invariants: every packet the parser accepts
// re-encodes to a packet that parses back to the same fields; counters are consistent.
#include <vector>

#include "endurance_driver/protocol/mip.h"
#include "fuzz_common.h"

namespace mip = endurance_driver::protocol::mip;
using endurance_driver::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mip::MipParser parser;
  mip::MipParser::Output out;
  endurance_driver::fuzz::feedChunked(
      data, size, [&](const std::uint8_t* p, std::size_t n) { parser.feed(p, n, out); });
  parser.finish(out);
  check(parser.stats().frames_ok == out.packets.size());
  check(parser.stats().bytes_discarded <= size);
  for (const auto& packet : out.packets) {
    const auto bytes = mip::encodePacket(packet);
    mip::MipParser again;
    mip::MipParser::Output out2;
    again.feed(bytes.data(), bytes.size(), out2);
    check(out2.packets.size() == 1);
    check(out2.packets[0].fields.size() == packet.fields.size());
    check(mip::encodePacket(out2.packets[0]) == bytes);
  }
  return 0;
}
