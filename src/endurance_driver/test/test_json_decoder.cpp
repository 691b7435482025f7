#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "endurance_driver/protocol/pa500.h"
#include "json_decoder.h"
#include "test_util.h"

namespace endurance_driver {
namespace {

using protocol::DecoderOptions;
using protocol::makeJsonDecoder;

TEST(JsonDecoder, Pd0FileGivesOneLinePerEnsemble) {
  const auto data = test::readFile(test::dataPath("pd0/adcp_auv_51.pd0"));
  auto dec = makeJsonDecoder("pd0", DecoderOptions{});
  std::ostringstream out;
  dec->feed(data.data(), data.size(), out);
  dec->finish(out);
  std::istringstream lines(out.str());
  std::string line;
  std::size_t n = 0;
  while (std::getline(lines, line)) {
    ++n;
    EXPECT_EQ(line.front(), '{');
    EXPECT_EQ(line.back(), '}');
    EXPECT_NE(line.find("\"ensemble_number\":"), std::string::npos);
  }
  EXPECT_EQ(n, 51u);
  EXPECT_NE(out.str().find("\"ensemble_number\":14,"), std::string::npos);
  EXPECT_NE(out.str().find("\"range\":[14.23,14.26,13.69,14.81]"), std::string::npos);
  EXPECT_EQ(dec->stats().frames_ok, 51u);
}

TEST(JsonDecoder, Pa500NoReturnIsInfinityAsInSensorMsgsRange) {
  auto dec = makeJsonDecoder("pa500", DecoderOptions{});
  std::ostringstream out;
  const std::string in = protocol::pa500::encode(2.5) + protocol::pa500::encode(0.0);
  dec->feed(reinterpret_cast<const std::uint8_t*>(in.data()), in.size(), out);
  EXPECT_EQ(out.str(),
            "{\"type\":\"range\",\"range\":2.5,\"valid\":true}\n"
            "{\"type\":\"range\",\"range\":\"+inf\",\"valid\":false}\n");
}

TEST(JsonDecoder, UnknownProtocolAndBadOptionsAreNamed) {
  EXPECT_THROW(makeJsonDecoder("nmea", DecoderOptions{}), std::invalid_argument);
  DecoderOptions o;
  o.paro_unit = "atm";
  try {
    makeJsonDecoder("paro", o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("paro_unit"), std::string::npos);
  }
  for (const auto& name : protocol::protocolNames()) {
    EXPECT_NO_THROW(makeJsonDecoder(name, DecoderOptions{})) << name;
  }
}

TEST(JsonDecoder, StringsAreEscaped) {
  EXPECT_EQ(protocol::jsonString("a\"b\\c\x01"), "\"a\\\"b\\\\c\\u0001\"");
  EXPECT_EQ(protocol::jsonNumber(NAN), "null");
}

}  // namespace
}  // namespace endurance_driver
