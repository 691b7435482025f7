#include <gtest/gtest.h>

#include "endurance_driver/protocol/copley.h"
#include "test_util.h"

namespace endurance_driver {
namespace {

namespace copley = protocol::copley;
using protocol::ParserStats;
using test::Bytes;

TEST(Copley, CommandEncoding) {
  EXPECT_EQ(copley::encodeCommand(copley::getCommand(copley::kRegMotorPosition)), "g r0x32\r");
  EXPECT_EQ(copley::encodeCommand(copley::setCommand(copley::kRegDesiredState, 21)),
            "s r0x24 21\r");
  EXPECT_EQ(copley::encodeCommand(copley::setCommand(copley::kRegTrajectoryPosition, -4000, 2)),
            "2 s r0xca -4000\r");
  EXPECT_EQ(copley::encodeCommand(copley::trajectoryCommand(1)), "t 1\r");
}

TEST(Copley, CommandParseRoundTrip) {
  for (const auto& c : {copley::getCommand(0xA0), copley::setCommand(0xCA, -123456, 5),
                        copley::trajectoryCommand(0)}) {
    std::string line = copley::encodeCommand(c);
    line.pop_back();
    const auto back = copley::CopleyParser::parseCommand(line);
    ASSERT_TRUE(back.has_value()) << line;
    EXPECT_EQ(back->type, c.type);
    EXPECT_EQ(back->reg, c.reg);
    EXPECT_EQ(back->value, c.value);
    EXPECT_EQ(back->node, c.node);
  }
  EXPECT_FALSE(copley::CopleyParser::parseCommand("g 0x32").has_value());
  EXPECT_FALSE(copley::CopleyParser::parseCommand("s r0x24").has_value());
  EXPECT_FALSE(copley::CopleyParser::parseCommand("x r0x24 1").has_value());
}

TEST(Copley, RepliesArePairedWithCommandsAndFillDriveState) {
  copley::CopleyParser parser;
  parser.expect(copley::getCommand(copley::kRegMotorPosition));
  parser.expect(copley::getCommand(copley::kRegActualCurrent));
  parser.expect(copley::getCommand(copley::kRegEventStatus));
  parser.expect(copley::setCommand(copley::kRegDesiredState, 21));
  parser.expect(copley::getCommand(0x999));
  const Bytes in = test::toBytes("v -123456\rv 250\rv 4096\rok\re 9\r");
  std::vector<copley::Reply> out;
  parser.feed(in.data(), in.size(), out);
  ASSERT_EQ(out.size(), 5u);
  copley::DriveState state;
  for (const auto& r : out) {
    EXPECT_TRUE(r.has_command);
    state.apply(r);
  }
  EXPECT_TRUE(state.has_position);
  EXPECT_EQ(state.position_counts, -123456);
  EXPECT_DOUBLE_EQ(state.current, 2.5);
  EXPECT_EQ(state.event_status, 4096u);
  EXPECT_FALSE(state.has_faults);
  EXPECT_EQ(out[3].type, copley::Reply::Type::kOk);
  EXPECT_EQ(out[4].type, copley::Reply::Type::kError);
  EXPECT_EQ(out[4].error_code, 9);
  EXPECT_EQ(parser.pending(), 0u);
  EXPECT_EQ(parser.unsolicited(), 0u);
}

TEST(Copley, LostReplyDropsItsCommandSoLaterRepliesStayPaired) {
  copley::CopleyParser parser;
  parser.expect(copley::getCommand(copley::kRegMotorPosition));
  parser.expect(copley::getCommand(copley::kRegActualCurrent));
  const Bytes in = test::toBytes("#%!\rv 250\r");
  std::vector<copley::Reply> out;
  parser.feed(in.data(), in.size(), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].command.reg, copley::kRegActualCurrent);
  EXPECT_EQ(parser.stats().malformed, 1u);
}

TEST(Copley, RoundTripAndRobustness) {
  std::vector<std::string> frames;
  for (int i = 0; i < 12; ++i) {
    copley::Reply r;
    r.type = i % 4 == 3   ? copley::Reply::Type::kError
             : i % 4 == 2 ? copley::Reply::Type::kOk
                          : copley::Reply::Type::kValue;
    r.value = 1000 * i - 5000;
    r.error_code = 10 + i;
    frames.push_back(copley::encodeReply(r));
  }
  const test::Codec codec = [](const Bytes& stream, std::size_t chunk, ParserStats* stats) {
    copley::CopleyParser parser;
    std::vector<copley::Reply> out;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
      parser.feed(stream.data() + i, std::min(chunk, stream.size() - i), out);
    }
    parser.finish();
    *stats = parser.stats();
    std::vector<std::string> re;
    for (const auto& r : out) {
      re.push_back(copley::encodeReply(r));
    }
    return re;
  };
  test::RobustnessOptions o;
  o.has_checksum = false;
  test::runRobustness(frames, codec, o);
}

}  // namespace
}  // namespace endurance_driver
