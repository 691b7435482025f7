#include "endurance_driver/protocol/mip.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace endurance_driver {
namespace protocol {
namespace mip {

namespace {

constexpr double kGaussToTesla = 1e-4;

std::uint32_t readU32(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}

std::uint16_t readU16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

float readFloat(const std::uint8_t* p) {
  const std::uint32_t bits = readU32(p);
  float f = 0.0F;
  std::memcpy(&f, &bits, sizeof(f));
  return f;
}

double readDouble(const std::uint8_t* p) {
  const std::uint64_t bits = (static_cast<std::uint64_t>(readU32(p)) << 32) | readU32(p + 4);
  double d = 0.0;
  std::memcpy(&d, &bits, sizeof(d));
  return d;
}

void putU32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  v.push_back(static_cast<std::uint8_t>(x >> 24));
  v.push_back(static_cast<std::uint8_t>(x >> 16));
  v.push_back(static_cast<std::uint8_t>(x >> 8));
  v.push_back(static_cast<std::uint8_t>(x));
}

void putU16(std::vector<std::uint8_t>& v, std::uint16_t x) {
  v.push_back(static_cast<std::uint8_t>(x >> 8));
  v.push_back(static_cast<std::uint8_t>(x));
}

void putFloat(std::vector<std::uint8_t>& v, double x) {
  const auto f = static_cast<float>(x);
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof(bits));
  putU32(v, bits);
}

void putDouble(std::vector<std::uint8_t>& v, double x) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof(bits));
  putU32(v, static_cast<std::uint32_t>(bits >> 32));
  putU32(v, static_cast<std::uint32_t>(bits));
}

// Splits a payload into fields; false when the field lengths do not tile the payload exactly.
bool splitFields(const std::uint8_t* payload, std::size_t len, MipPacket& packet) {
  std::size_t pos = 0;
  while (pos < len) {
    const std::size_t flen = payload[pos];
    if (flen < 2 || pos + flen > len) {
      return false;
    }
    MipField field;
    field.descriptor = payload[pos + 1];
    field.data.assign(payload + pos + 2, payload + pos + flen);
    packet.fields.push_back(std::move(field));
    pos += flen;
  }
  return true;
}

}  // namespace

Rep145 toRep145(const AhrsSample& s) {
  using Quat = std::array<double, 4>;
  auto mul = [](const Quat& a, const Quat& b) -> Quat {
    return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
  };
  // ENU <- NED: 180 deg about (1, 1, 0)/sqrt(2).   FRD <- FLU: 180 deg about x.
  const Quat enu_from_ned{0.0, M_SQRT1_2, M_SQRT1_2, 0.0};
  const Quat frd_from_flu{0.0, 1.0, 0.0, 0.0};
  Rep145 r;
  r.q_enu_flu = mul(mul(enu_from_ned, s.quaternion), frd_from_flu);
  r.gyro = {s.gyro[0], -s.gyro[1], -s.gyro[2]};
  r.accel = {s.accel[0], -s.accel[1], -s.accel[2]};
  return r;
}

std::uint16_t fletcher16(const std::uint8_t* data, std::size_t n) {
  std::uint8_t a = 0;
  std::uint8_t b = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a = static_cast<std::uint8_t>(a + data[i]);
    b = static_cast<std::uint8_t>(b + a);
  }
  return static_cast<std::uint16_t>((a << 8) | b);
}

bool FrameFormat::checksumOk(const std::uint8_t* frame, std::size_t length) const {
  return fletcher16(frame, length - 2) == readU16(frame + length - 2);
}

void MipParser::feed(const std::uint8_t* data, std::size_t n, Output& out) {
  framer_.feed(data, n, stats_, [&](const std::uint8_t* frame, std::size_t length) {
    return onFrame(frame, length, out);
  });
}

void MipParser::finish(Output& out) {
  framer_.finish(stats_, [&](const std::uint8_t* frame, std::size_t length) {
    return onFrame(frame, length, out);
  });
}

bool MipParser::onFrame(const std::uint8_t* frame, std::size_t length, Output& out) {
  MipPacket packet;
  packet.descriptor_set = frame[2];
  if (!splitFields(frame + FrameFormat::kHeaderLength, length - FrameFormat::kHeaderLength - 2,
                   packet)) {
    return false;
  }
  if (packet.descriptor_set == kSensorDataSet) {
    AhrsSample sample;
    if (decodeAhrs(packet, sample)) {
      out.ahrs.push_back(sample);
    } else {
      ++stats_.malformed;
    }
  }
  out.packets.push_back(std::move(packet));
  return true;
}

bool decodeAhrs(const MipPacket& packet, AhrsSample& out) {
  if (packet.descriptor_set != kSensorDataSet) {
    return false;
  }
  out = AhrsSample{};
  for (const MipField& f : packet.fields) {
    const std::uint8_t* d = f.data.data();
    const std::size_t len = f.data.size();
    switch (f.descriptor) {
      case kScaledAccel:
      case kScaledGyro:
      case kScaledMag: {
        if (len != 12) {
          return false;
        }
        const double scale = f.descriptor == kScaledAccel ? kStandardGravity
                             : f.descriptor == kScaledMag ? kGaussToTesla
                                                          : 1.0;
        std::array<double, 3> v{};
        for (int i = 0; i < 3; ++i) {
          v[i] = readFloat(d + 4 * i) * scale;
        }
        if (f.descriptor == kScaledAccel) {
          out.accel = v;
          out.has_accel = true;
        } else if (f.descriptor == kScaledGyro) {
          out.gyro = v;
          out.has_gyro = true;
        } else {
          out.mag = v;
          out.has_mag = true;
        }
        break;
      }
      case kQuaternion:
        if (len != 16) {
          return false;
        }
        for (int i = 0; i < 4; ++i) {
          out.quaternion[i] = readFloat(d + 4 * i);
        }
        out.has_quaternion = true;
        break;
      case kInternalTimestamp:
        if (len != 4) {
          return false;
        }
        out.internal_ticks = readU32(d);
        out.internal_time = out.internal_ticks * kInternalTickSeconds;
        out.has_internal_time = true;
        break;
      case kGpsCorrelationTimestamp:
        if (len != 12) {
          return false;
        }
        out.gps_time_of_week = readDouble(d);
        out.gps_week = readU16(d + 8);
        out.gps_time_flags = readU16(d + 10);
        out.has_gps_time = true;
        break;
      default:
        break;  // other sensor fields are kept raw in the packet
    }
  }
  return true;
}

std::vector<std::uint8_t> encodePacket(const MipPacket& packet) {
  std::vector<std::uint8_t> out{kSync1, kSync2, packet.descriptor_set, 0};
  std::size_t payload = 0;
  for (const MipField& f : packet.fields) {
    if (f.data.size() > 253) {
      throw std::invalid_argument("mip: field data longer than 253 bytes");
    }
    payload += f.data.size() + 2;
    out.push_back(static_cast<std::uint8_t>(f.data.size() + 2));
    out.push_back(f.descriptor);
    out.insert(out.end(), f.data.begin(), f.data.end());
  }
  if (payload > 255) {
    throw std::invalid_argument("mip: payload longer than 255 bytes");
  }
  out[3] = static_cast<std::uint8_t>(payload);
  putU16(out, fletcher16(out.data(), out.size()));
  return out;
}

std::vector<std::uint8_t> encodeAhrs(const AhrsSample& s) {
  MipPacket packet;
  packet.descriptor_set = kSensorDataSet;
  auto vec3 = [&packet](std::uint8_t desc, const std::array<double, 3>& v, double scale) {
    MipField f;
    f.descriptor = desc;
    for (double x : v) {
      putFloat(f.data, x / scale);
    }
    packet.fields.push_back(std::move(f));
  };
  if (s.has_accel) {
    vec3(kScaledAccel, s.accel, kStandardGravity);
  }
  if (s.has_gyro) {
    vec3(kScaledGyro, s.gyro, 1.0);
  }
  if (s.has_mag) {
    vec3(kScaledMag, s.mag, kGaussToTesla);
  }
  if (s.has_quaternion) {
    MipField f;
    f.descriptor = kQuaternion;
    for (double x : s.quaternion) {
      putFloat(f.data, x);
    }
    packet.fields.push_back(std::move(f));
  }
  if (s.has_internal_time) {
    MipField f;
    f.descriptor = kInternalTimestamp;
    putU32(f.data, s.internal_ticks);
    packet.fields.push_back(std::move(f));
  }
  if (s.has_gps_time) {
    MipField f;
    f.descriptor = kGpsCorrelationTimestamp;
    putDouble(f.data, s.gps_time_of_week);
    putU16(f.data, s.gps_week);
    putU16(f.data, s.gps_time_flags);
    packet.fields.push_back(std::move(f));
  }
  return encodePacket(packet);
}

std::vector<std::uint8_t> encodePing() {
  MipPacket packet;
  packet.descriptor_set = kBaseCommandSet;
  packet.fields.push_back(MipField{0x01, {}});
  return encodePacket(packet);
}

std::vector<std::uint8_t> encodeResume() {
  MipPacket packet;
  packet.descriptor_set = kBaseCommandSet;
  packet.fields.push_back(MipField{0x06, {}});
  return encodePacket(packet);
}

}  // namespace mip
}  // namespace protocol
}  // namespace endurance_driver
