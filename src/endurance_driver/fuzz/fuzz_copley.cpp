// libFuzzer target: Copley replies (paired with pending commands) and the command parser.
#include <string>
#include <vector>

#include "endurance_driver/protocol/copley.h"
#include "fuzz_common.h"

namespace copley = endurance_driver::protocol::copley;
using endurance_driver::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  copley::CopleyParser parser;
  for (int i = 0; i < 8; ++i) {
    parser.expect(
        copley::getCommand(i % 2 ? copley::kRegMotorPosition : copley::kRegActualCurrent));
  }
  std::vector<copley::Reply> out;
  endurance_driver::fuzz::feedChunked(
      data, size, [&](const std::uint8_t* p, std::size_t n) { parser.feed(p, n, out); });
  parser.finish();
  check(parser.stats().frames_ok == out.size());
  copley::DriveState state;
  for (const auto& r : out) {
    state.apply(r);
    const std::string line = copley::encodeReply(r);
    const auto back = copley::CopleyParser::parseReply(line.substr(0, line.size() - 1));
    check(back.has_value() && back->type == r.type);
  }
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (const auto cmd = copley::CopleyParser::parseCommand(text)) {
    std::string line = copley::encodeCommand(*cmd);
    line.pop_back();
    const auto back = copley::CopleyParser::parseCommand(line);
    check(back.has_value() && back->reg == cmd->reg && back->value == cmd->value);
  }
  return 0;
}
