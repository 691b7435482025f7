#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "endurance_driver/protocol/ascii_util.h"
#include "endurance_driver/protocol/sonde.h"
#include "test_util.h"

namespace endurance_driver {
namespace {

namespace sonde = protocol::sonde;
using protocol::ParserStats;
using test::Bytes;

// Reads the test_data list of a twdb/sonde "*_txt_test.txt" file:
// ['MM/DD/YYYY hh:mm:ss', v1, v2, ...]
std::map<long long, std::vector<double>> expectedRecords(const std::string& rel) {
  const Bytes file = test::readFile(test::dataPath(rel));
  std::istringstream in(std::string(file.begin(), file.end()));
  std::map<long long, std::vector<double>> out;
  std::string line;
  while (std::getline(in, line)) {
    const auto q1 = line.find("['");
    if (q1 != 0 || line.size() < 12 || line[2] < '0' || line[2] > '9') {
      continue;
    }
    const auto q2 = line.find('\'', q1 + 2);
    const std::string ts = line.substr(q1 + 2, q2 - q1 - 2);
    const int mo = std::stoi(ts.substr(0, 2));
    const int d = std::stoi(ts.substr(3, 2));
    const int y = std::stoi(ts.substr(6, 4));
    const int h = std::stoi(ts.substr(11, 2));
    const int mi = std::stoi(ts.substr(14, 2));
    const int s = std::stoi(ts.substr(17, 2));
    std::vector<double> values;
    std::string rest = line.substr(q2 + 1);
    for (auto field : protocol::splitFields(rest, ',')) {
      field = protocol::trim(field);
      while (!field.empty() && (field.back() == ']' || field.back() == ' ')) {
        field.remove_suffix(1);
      }
      if (const auto v = protocol::parseDouble(field)) {
        values.push_back(*v);
      }
    }
    out[std::llround(protocol::unixTime(y, mo, d, h, mi, s))] = values;
  }
  return out;
}

std::vector<sonde::SondeSample> parseFile(const std::string& rel, const sonde::SondeFormat& fmt,
                                          ParserStats* stats) {
  const Bytes data = test::readFile(test::dataPath(rel));
  sonde::SondeParser parser(fmt);
  std::vector<sonde::SondeSample> out;
  parser.feed(data.data(), data.size(), out);
  parser.finish();
  *stats = parser.stats();
  return out;
}

TEST(Sonde, HydrolabLavacaFileMatchesExpectedValues) {
  const auto fmt = sonde::SondeFormat::fromSpec(
      "date:mmddyy,time:hhmmss,temperature:degC,specific_conductance:mS/cm,salinity:ppt,"
      "do_saturation:percent,orp:mV,depth:m,battery:V",
      ' ', true);
  ParserStats stats;
  const auto samples = parseFile("sonde/LAV_20050420_CDT_HY000_000.txt", fmt, &stats);
  EXPECT_GT(samples.size(), 800u);
  const auto expected = expectedRecords("sonde/LAV_20050420_CDT_HY000_000_txt_test.txt");
  ASSERT_EQ(expected.size(), 13u);
  std::size_t matched = 0;
  for (const auto& s : samples) {
    ASSERT_TRUE(s.has_time);
    const auto it = expected.find(std::llround(s.time));
    if (it == expected.end()) {
      continue;
    }
    ++matched;
    const auto& v = it->second;
    ASSERT_EQ(v.size(), 6u);
    EXPECT_NEAR(s.temperature, v[0], 1e-9);
    EXPECT_NEAR(s.specific_conductance, v[1] * 0.1, 1e-9);  // mS/cm -> S/m
    EXPECT_NEAR(s.salinity, v[2], 1e-9);
    EXPECT_NEAR(s.do_saturation, v[3], 1e-9);
    EXPECT_NEAR(s.depth, v[4], 1e-9);
    EXPECT_NEAR(s.battery, v[5], 1e-9);
    EXPECT_TRUE(std::isnan(s.orp));  // the logger printed N/A for redox
  }
  EXPECT_EQ(matched, expected.size());
}

TEST(Sonde, HydrolabSanMarcosFileWithDateLinesMatchesExpectedValues) {
  const auto fmt = sonde::SondeFormat::fromSpec(
      "time:hhmmss,temperature:degC,specific_conductance:mS/cm,salinity:ppt,"
      "do_saturation:percent,do_concentration:mg/L,depth:ft,battery:V",
      ' ', true);
  ParserStats stats;
  const auto samples = parseFile("sonde/SAN_20070514_CDT_HY1811_000.txt", fmt, &stats);
  EXPECT_GT(samples.size(), 800u);
  const auto expected = expectedRecords("sonde/SAN_20070514_CDT_HY1811_000_txt_test.txt");
  ASSERT_EQ(expected.size(), 9u);
  std::size_t matched = 0;
  for (const auto& s : samples) {
    ASSERT_TRUE(s.has_time);
    const auto it = expected.find(std::llround(s.time));
    if (it == expected.end()) {
      continue;
    }
    ++matched;
    const auto& v = it->second;
    ASSERT_EQ(v.size(), 7u);
    EXPECT_NEAR(s.temperature, v[0], 1e-9);
    EXPECT_NEAR(s.specific_conductance, v[1] * 0.1, 1e-9);
    EXPECT_NEAR(s.salinity, v[2], 1e-9);
    EXPECT_NEAR(s.do_saturation, v[3], 1e-9);
    EXPECT_NEAR(s.do_concentration, v[4], 1e-9);
    EXPECT_NEAR(s.depth, v[5] * 0.3048, 1e-9);  // feet -> m
    EXPECT_NEAR(s.battery, v[6], 1e-9);
  }
  EXPECT_EQ(matched, expected.size());
  // First record: 05/14/2007 09:00:00 from the "Date (MMDDYY) : 051407" line.
  EXPECT_DOUBLE_EQ(samples.front().time, protocol::unixTime(2007, 5, 14, 9, 0, 0));
}

TEST(Sonde, NineInstrumentCsvInConfiguredOrder) {
  const auto fmt = sonde::SondeFormat::fromSpec(
      "time:hh:mm:ss,depth:m,conductivity:mS/cm,temperature:degC,pressure:dbar,ph,orp:mV,"
      "chlorophyll,turbidity,cdom,ambient_light");
  sonde::SondeParser parser(fmt);
  const Bytes in = test::toBytes("12:30:05.5,10.25,0.512,0.35,10.3,7.9,250,1.2,0.4,3.1,N/A\r\n");
  std::vector<sonde::SondeSample> out;
  parser.feed(in.data(), in.size(), out);
  ASSERT_EQ(out.size(), 1u);
  const auto& s = out[0];
  EXPECT_FALSE(s.has_time);  // a time of day without any date
  EXPECT_DOUBLE_EQ(s.depth, 10.25);
  EXPECT_DOUBLE_EQ(s.conductivity, 0.0512);
  EXPECT_DOUBLE_EQ(s.temperature, 0.35);
  EXPECT_DOUBLE_EQ(s.pressure, 103000.0);
  EXPECT_DOUBLE_EQ(s.ph, 7.9);
  EXPECT_DOUBLE_EQ(s.orp, 0.25);
  EXPECT_DOUBLE_EQ(s.chlorophyll, 1.2);
  EXPECT_DOUBLE_EQ(s.turbidity, 0.4);
  EXPECT_DOUBLE_EQ(s.cdom, 3.1);
  EXPECT_TRUE(std::isnan(s.ambient_light));
}

TEST(Sonde, BadSpecNamesTheTokenAndTheAllowedValues) {
  try {
    sonde::SondeFormat::fromSpec("depth:m,salinty");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("salinty"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("salinity"), std::string::npos);
  }
  try {
    sonde::SondeFormat::fromSpec("depth:fathoms");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fathoms"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ft"), std::string::npos);
  }
}

TEST(Sonde, WrongFieldCountAndJunkAreMalformed) {
  const auto fmt = sonde::SondeFormat::fromSpec("depth,temperature,ph");
  sonde::SondeParser parser(fmt);
  const Bytes in = test::toBytes("1.0,2.0\r\n1.0,2.0,3.0,4.0\r\n1.0,x,3.0\r\n1.5,2.5,7.5\r\n");
  std::vector<sonde::SondeSample> out;
  parser.feed(in.data(), in.size(), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].ph, 7.5);
  EXPECT_EQ(parser.stats().malformed, 3u);
}

TEST(Sonde, RoundTripAndRobustness) {
  const auto fmt = sonde::SondeFormat::fromSpec(
      "unix_time,depth,conductivity,temperature,pressure,ph,orp:V,chlorophyll,turbidity,cdom,"
      "ambient_light");
  std::vector<std::string> frames;
  for (int i = 0; i < 10; ++i) {
    sonde::SondeSample s;
    s.has_time = true;
    s.time = 1700000000.125 + 0.1 * i;
    s.depth = 3.0 + 0.1 * i;
    s.conductivity = 0.0512 + 0.001 * i;
    s.temperature = 0.35 - 0.01 * i;
    s.pressure = 130000.0 + 981.0 * i;
    s.ph = 7.9;
    s.orp = 0.25;
    s.chlorophyll = 1.2;
    s.turbidity = i % 3 ? 0.4 : NAN;
    s.cdom = 3.1;
    s.ambient_light = 0.02;
    frames.push_back(sonde::encode(s, fmt));
  }
  const test::Codec codec = [fmt](const Bytes& stream, std::size_t chunk, ParserStats* stats) {
    sonde::SondeParser parser(fmt);
    std::vector<sonde::SondeSample> out;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
      parser.feed(stream.data() + i, std::min(chunk, stream.size() - i), out);
    }
    parser.finish();
    *stats = parser.stats();
    std::vector<std::string> re;
    for (const auto& s : out) {
      re.push_back(sonde::encode(s, fmt));
    }
    return re;
  };
  test::RobustnessOptions o;
  o.has_checksum = false;
  o.newline_after_garbage = true;
  test::runRobustness(frames, codec, o);
}

}  // namespace
}  // namespace endurance_driver
