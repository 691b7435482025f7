#include <gtest/gtest.h>

#include <stdexcept>

#include "endurance_driver/protocol/pa500.h"
#include "test_util.h"

namespace endurance_driver {
namespace {

namespace pa500 = protocol::pa500;
using protocol::ParserStats;
using test::Bytes;

TEST(Pa500, ParsesRangeAndNoReturn) {
  pa500::Pa500Parser parser(0.1, 50.0);
  const Bytes in = test::toBytes("012.345m\r\n000.000m\r\n075.000m\r\n000.050m\r\n001.000m\r\n");
  std::vector<pa500::RangeSample> out;
  parser.feed(in.data(), in.size(), out);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_TRUE(out[0].valid);
  EXPECT_DOUBLE_EQ(out[0].range, 12.345);
  EXPECT_FALSE(out[1].valid);  // no echo
  EXPECT_FALSE(out[2].valid);  // beyond max range
  EXPECT_FALSE(out[3].valid);  // inside the blanking distance
  EXPECT_TRUE(out[4].valid);
  EXPECT_EQ(parser.noReturns(), 3u);
  EXPECT_EQ(parser.stats().frames_ok, 5u);
}

TEST(Pa500, RejectsOtherWidthsAndUnits) {
  pa500::Pa500Parser parser;
  const Bytes in = test::toBytes("12.345m\r\n012.34m\r\n012.345f\r\n0a2.345m\r\n012,345m\r\n");
  std::vector<pa500::RangeSample> out;
  parser.feed(in.data(), in.size(), out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(parser.stats().malformed, 5u);
}

TEST(Pa500, LeadingGarbageOnTheLineIsDiscarded) {
  pa500::Pa500Parser parser;
  const Bytes in = test::toBytes("\x01\xff#012.345m\r\n");
  std::vector<pa500::RangeSample> out;
  parser.feed(in.data(), in.size(), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].range, 12.345);
  EXPECT_EQ(parser.stats().bytes_discarded, 3u);
}

TEST(Pa500, InvalidWindowThrowsWithTheAllowedRange) {
  try {
    pa500::Pa500Parser p(5.0, 1.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_range"), std::string::npos);
  }
}

TEST(Pa500, RoundTripAndRobustness) {
  EXPECT_EQ(pa500::encode(12.345), "012.345m\r\n");
  EXPECT_EQ(pa500::encode(NAN), "000.000m\r\n");
  EXPECT_EQ(pa500::encode(1234.0), "999.999m\r\n");
  std::vector<std::string> frames;
  for (int i = 0; i < 12; ++i) {
    frames.push_back(pa500::encode(0.75 + 1.3 * i));
  }
  const test::Codec codec = [](const Bytes& stream, std::size_t chunk, ParserStats* stats) {
    pa500::Pa500Parser parser;
    std::vector<pa500::RangeSample> out;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
      parser.feed(stream.data() + i, std::min(chunk, stream.size() - i), out);
    }
    parser.finish();
    *stats = parser.stats();
    std::vector<std::string> re;
    for (const auto& s : out) {
      re.push_back(pa500::encode(s.range));
    }
    return re;
  };
  test::RobustnessOptions o;
  o.has_checksum = false;
  test::runRobustness(frames, codec, o);
}

}  // namespace
}  // namespace endurance_driver
