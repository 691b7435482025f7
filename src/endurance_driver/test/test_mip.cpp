#include <gtest/gtest.h>

#include <cmath>

#include "endurance_driver/protocol/mip.h"
#include "test_util.h"

namespace endurance_driver {
namespace {

using protocol::ParserStats;
namespace mip = protocol::mip;
using test::Bytes;

mip::AhrsSample makeSample(int i) {
  mip::AhrsSample s;
  s.has_accel = true;
  s.accel = {0.01 * i, -0.02 * i, -9.80665};
  s.has_gyro = true;
  s.gyro = {0.001 * i, 0.002, -0.003 * i};
  s.has_quaternion = true;
  const double yaw = 0.05 * i;
  s.quaternion = {std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2)};
  s.has_internal_time = true;
  s.internal_ticks = 62500u * static_cast<unsigned>(i);
  s.internal_time = s.internal_ticks * mip::kInternalTickSeconds;
  s.has_gps_time = i % 2 == 0;
  s.gps_time_of_week = 345600.25 + i * 0.01;
  s.gps_week = 2345;
  s.gps_time_flags = 7;
  return s;
}

std::vector<std::string> decodeAll(const Bytes& stream, std::size_t chunk, ParserStats* stats) {
  mip::MipParser parser;
  mip::MipParser::Output out;
  for (std::size_t i = 0; i < stream.size(); i += chunk) {
    parser.feed(stream.data() + i, std::min(chunk, stream.size() - i), out);
  }
  parser.finish(out);
  *stats = parser.stats();
  std::vector<std::string> re;
  for (const auto& p : out.packets) {
    const auto b = mip::encodePacket(p);
    re.emplace_back(b.begin(), b.end());
  }
  return re;
}

TEST(Mip, FletcherChecksumOfPingCommand) {
  // Ping = 75 65 01 02 02 01 + checksum; a = sum, b = running sum of sums.
  const Bytes ping = mip::encodePing();
  ASSERT_EQ(ping.size(), 8u);
  std::uint8_t a = 0;
  std::uint8_t b = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    a = static_cast<std::uint8_t>(a + ping[i]);
    b = static_cast<std::uint8_t>(b + a);
  }
  EXPECT_EQ(ping[6], a);
  EXPECT_EQ(ping[7], b);
  EXPECT_EQ(ping[2], 0x01);
  EXPECT_EQ(ping[4], 0x02);  // field length includes length and descriptor bytes
  EXPECT_EQ(ping[5], 0x01);
  // The value published in the MIP manual's ping example: 0xE0 0xC6.
  EXPECT_EQ(ping[6], 0xE0);
  EXPECT_EQ(ping[7], 0xC6);
}

TEST(Mip, RoundTripConvertsUnitsToSi) {
  const mip::AhrsSample in = makeSample(3);
  const Bytes bytes = mip::encodeAhrs(in);
  mip::MipParser parser;
  mip::MipParser::Output out;
  parser.feed(bytes.data(), bytes.size(), out);
  ASSERT_EQ(out.ahrs.size(), 1u);
  const auto& s = out.ahrs[0];
  ASSERT_TRUE(s.has_accel && s.has_gyro && s.has_quaternion && s.has_internal_time);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.accel[i], in.accel[i], 1e-5);
    EXPECT_NEAR(s.gyro[i], in.gyro[i], 1e-7);
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(s.quaternion[i], in.quaternion[i], 1e-7);
  }
  EXPECT_EQ(s.internal_ticks, 187500u);
  EXPECT_DOUBLE_EQ(s.internal_time, 3.0);
  EXPECT_FALSE(s.has_gps_time);
  // Accelerometer field carries g on the wire: -9.80665 m/s^2 is exactly -1.0f.
  const std::uint8_t minus_one_g[4] = {0xBF, 0x80, 0x00, 0x00};
  EXPECT_TRUE(std::equal(minus_one_g, minus_one_g + 4, bytes.begin() + 4 + 2 + 8));
  EXPECT_EQ(parser.stats().frames_ok, 1u);
}

TEST(Mip, GpsTimestampRoundTrip) {
  const mip::AhrsSample in = makeSample(4);
  const Bytes bytes = mip::encodeAhrs(in);
  mip::MipParser parser;
  mip::MipParser::Output out;
  parser.feed(bytes.data(), bytes.size(), out);
  ASSERT_EQ(out.ahrs.size(), 1u);
  EXPECT_TRUE(out.ahrs[0].has_gps_time);
  EXPECT_DOUBLE_EQ(out.ahrs[0].gps_time_of_week, in.gps_time_of_week);
  EXPECT_EQ(out.ahrs[0].gps_week, 2345);
  EXPECT_EQ(out.ahrs[0].gps_time_flags, 7);
}

TEST(Mip, WrongFieldLengthIsMalformedNotDecoded) {
  mip::MipPacket p;
  p.descriptor_set = mip::kSensorDataSet;
  p.fields.push_back(mip::MipField{mip::kScaledGyro, Bytes(8, 0)});  // 12 expected
  const Bytes bytes = mip::encodePacket(p);
  mip::MipParser parser;
  mip::MipParser::Output out;
  parser.feed(bytes.data(), bytes.size(), out);
  EXPECT_EQ(out.ahrs.size(), 0u);
  EXPECT_EQ(parser.stats().malformed, 1u);
}

TEST(Mip, Robustness) {
  std::vector<std::string> frames;
  for (int i = 0; i < 12; ++i) {
    const Bytes b = mip::encodeAhrs(makeSample(i));
    frames.emplace_back(b.begin(), b.end());
  }
  test::runRobustness(frames, decodeAll, test::RobustnessOptions{});
}

TEST(Mip, BadPacketDoesNotHideTheNextOne) {
  // A header claiming a long payload, followed at once by a good packet: the good packet must
  // come out as soon as the bogus length is exhausted (and at the latest on finish()).
  Bytes stream = {mip::kSync1, mip::kSync2, 0x80, 200};
  const Bytes good = mip::encodeAhrs(makeSample(1));
  stream.insert(stream.end(), good.begin(), good.end());
  mip::MipParser parser;
  mip::MipParser::Output out;
  parser.feed(stream.data(), stream.size(), out);
  parser.finish(out);
  EXPECT_EQ(out.ahrs.size(), 1u);
  EXPECT_EQ(parser.stats().truncated, 1u);
}

}  // namespace
}  // namespace endurance_driver

namespace endurance_driver {
namespace {

TEST(Mip, Rep145ConversionOfLevelNorthFacingSensor) {
  // Level sensor facing north: identity attitude in NED; in ENU the FLU body faces north,
  // i.e. yaw = +90 deg about z: q = (cos 45, 0, 0, sin 45).
  mip::AhrsSample s;
  s.quaternion = {1.0, 0.0, 0.0, 0.0};
  s.gyro = {0.1, 0.2, 0.3};
  s.accel = {0.0, 0.0, -mip::kStandardGravity};  // specific force at rest, FRD
  const auto r = mip::toRep145(s);
  EXPECT_NEAR(std::fabs(r.q_enu_flu[0]), M_SQRT1_2, 1e-12);
  EXPECT_NEAR(std::fabs(r.q_enu_flu[3]), M_SQRT1_2, 1e-12);
  EXPECT_NEAR(r.q_enu_flu[1], 0.0, 1e-12);
  EXPECT_NEAR(r.q_enu_flu[2], 0.0, 1e-12);
  EXPECT_GT(r.q_enu_flu[0] * r.q_enu_flu[3], 0.0);  // same sign: +90 deg, not -90
  EXPECT_DOUBLE_EQ(r.gyro[1], -0.2);
  EXPECT_DOUBLE_EQ(r.gyro[2], -0.3);
  EXPECT_DOUBLE_EQ(r.accel[2], mip::kStandardGravity);  // REP-145: +g up at rest
}

TEST(Mip, Rep145ConversionOfEastFacingSensor) {
  // Facing east: yaw 90 deg in NED (about down) -> yaw 0 in ENU.
  mip::AhrsSample s;
  s.quaternion = {M_SQRT1_2, 0.0, 0.0, M_SQRT1_2};
  const auto r = mip::toRep145(s);
  EXPECT_NEAR(std::fabs(r.q_enu_flu[0]), 1.0, 1e-12);
}

}  // namespace
}  // namespace endurance_driver
