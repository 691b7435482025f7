// LORD MicroStrain MIP binary protocol: AHRS data (3DM-GX3/GX4/GX5 class instruments).
//
// Implements "MIP DCP (Data Communications Protocol)" as published in the LORD MicroStrain
// 3DM-GX4-25 / 3DM-GX5-25 "Data Communications Protocol Manual", sections
//   "MIP Packet Overview"  - packet = 0x75 0x65 <descriptor set> <payload length> <fields> <chk>,
//                            every field = <field length> <field descriptor> <data>,
//                            field length counts its own length and descriptor bytes;
//   "Fletcher Checksum"    - 8-bit Fletcher over sync bytes, header and payload:
//                            for each byte { a += b; b_sum += a; } transmitted as a, b_sum;
//   "Sensor Data (0x80)"   - 0x04 Scaled Accelerometer Vector (3 x float32, [g]),
//                            0x05 Scaled Gyro Vector (3 x float32, [rad/s]),
//                            0x06 Scaled Magnetometer Vector (3 x float32, [Gauss]),
//                            0x0A Quaternion (4 x float32, q0 = w first): attitude of the
//                                 sensor frame (x forward, y right, z down) in local NED,
//                                 i.e. v_ned = q * v_sensor * conj(q),
//                            0x0E Internal Timestamp (uint32 ticks, 62 500 ticks per second),
//                            0x12 GPS Correlation Timestamp (float64 GPS time of week [s],
//                                 uint16 GPS week, uint16 valid flags).
// All multi-byte values are big-endian; floats are IEEE-754.
// Other descriptor sets (commands, ACK/NACK replies, filter data) are framed, checksum-checked
// and counted, then reported as MipPacket with their raw fields so callers may use them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "endurance_driver/protocol/binary_framer.h"
#include "endurance_driver/protocol/parser_stats.h"

namespace endurance_driver {
namespace protocol {
namespace mip {

constexpr std::uint8_t kSync1 = 0x75;
constexpr std::uint8_t kSync2 = 0x65;
constexpr std::uint8_t kSensorDataSet = 0x80;
constexpr std::uint8_t kBaseCommandSet = 0x01;
constexpr std::uint8_t kScaledAccel = 0x04;
constexpr std::uint8_t kScaledGyro = 0x05;
constexpr std::uint8_t kScaledMag = 0x06;
constexpr std::uint8_t kQuaternion = 0x0A;
constexpr std::uint8_t kInternalTimestamp = 0x0E;
constexpr std::uint8_t kGpsCorrelationTimestamp = 0x12;
constexpr double kStandardGravity = 9.80665;     // [m/s^2] per g, as the instrument scales
constexpr double kInternalTickSeconds = 1.6e-5;  // [s] per internal tick (62 500 Hz)

/// One raw MIP field.
struct MipField {
  std::uint8_t descriptor = 0;
  std::vector<std::uint8_t> data;  ///< field data without its length/descriptor bytes
};

/// One checksum-verified MIP packet.
struct MipPacket {
  std::uint8_t descriptor_set = 0;
  std::vector<MipField> fields;
};

/// Decoded AHRS sample (descriptor set 0x80) in SI units, instrument frame.
struct AhrsSample {
  bool has_accel = false;
  std::array<double, 3> accel{};  ///< [m/s^2], instrument frame (converted from g)
  bool has_gyro = false;
  std::array<double, 3> gyro{};  ///< [rad/s], instrument frame
  bool has_mag = false;
  std::array<double, 3> mag{};  ///< [T], instrument frame (converted from Gauss)
  bool has_quaternion = false;
  std::array<double, 4> quaternion{1.0, 0.0, 0.0, 0.0};  ///< w, x, y, z; sensor in NED
  bool has_internal_time = false;
  std::uint32_t internal_ticks = 0;
  double internal_time = 0.0;  ///< [s] since instrument power-up (ticks / 62500)
  bool has_gps_time = false;
  double gps_time_of_week = 0.0;  ///< [s]
  std::uint16_t gps_week = 0;
  std::uint16_t gps_time_flags = 0;
};

/// MIP framing for BinaryFramer: 0x75 0x65, descriptor set, payload length, payload, then the
/// Fletcher-16 of everything before it (sent a, b).
struct FrameFormat {
  static constexpr std::uint8_t kSync1 = mip::kSync1;
  static constexpr std::uint8_t kSync2 = mip::kSync2;
  static constexpr std::size_t kHeaderLength = 4;  ///< sync pair, descriptor set, payload length
  std::size_t frameLength(const std::uint8_t* frame, std::size_t /*available*/) const {
    return kHeaderLength + frame[3] + 2;
  }
  bool checksumOk(const std::uint8_t* frame, std::size_t length) const;
};

/// Streaming MIP parser: feed arbitrary chunks, get packets back.
class MipParser {
 public:
  struct Output {
    std::vector<MipPacket> packets;  ///< every verified packet, any descriptor set
    std::vector<AhrsSample> ahrs;    ///< the 0x80 packets decoded
  };

  /// Feeds bytes and appends what became complete to `out`.
  void feed(const std::uint8_t* data, std::size_t n, Output& out);
  /// End of stream: a torn final packet counts as truncated; bytes after a bogus header are
  /// still searched for complete packets.
  void finish(Output& out);
  const ParserStats& stats() const { return stats_; }

 private:
  /// One checksum-verified frame: false when its fields do not tile the payload.
  bool onFrame(const std::uint8_t* frame, std::size_t length, Output& out);
  BinaryFramer<FrameFormat> framer_;
  ParserStats stats_;
};

/// Decodes a verified packet of the sensor data set; false when the set is not 0x80 or a
/// known field has the wrong length.
bool decodeAhrs(const MipPacket& packet, AhrsSample& out);

/// REP-103/145 view of a sample: orientation of the FLU body in ENU, rates and specific force
/// in FLU (the instrument's FRD axes: y and z change sign).
struct Rep145 {
  std::array<double, 4> q_enu_flu{1.0, 0.0, 0.0, 0.0};  ///< w, x, y, z
  std::array<double, 3> gyro{};                         ///< [rad/s] FLU
  std::array<double, 3> accel{};                        ///< [m/s^2] FLU, +g on z at rest level
};
Rep145 toRep145(const AhrsSample& s);

/// Fletcher-16 as MIP defines it: returns (a << 8) | b.
std::uint16_t fletcher16(const std::uint8_t* data, std::size_t n);

/// Serialises a packet (sync, header, fields, checksum). Throws std::invalid_argument when the
/// payload would exceed 255 bytes.
std::vector<std::uint8_t> encodePacket(const MipPacket& packet);

/// Encodes an AHRS sample as a 0x80 packet with the fields it has (SI in, instrument units out).
std::vector<std::uint8_t> encodeAhrs(const AhrsSample& sample);

/// Base command "Ping" (0x01, 0x01) and "Resume" (0x01, 0x06), for the driver's start-up.
std::vector<std::uint8_t> encodePing();
std::vector<std::uint8_t> encodeResume();

}  // namespace mip
}  // namespace protocol
}  // namespace endurance_driver
