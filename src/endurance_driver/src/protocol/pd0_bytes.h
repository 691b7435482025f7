// Little-endian field access and the ensemble checksum shared by the PD0 decoder, encoder and
// stream parser (internal, not installed). RDI PD0 sends every multi-byte value little-endian.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace endurance_driver {
namespace protocol {
namespace pd0 {
namespace detail {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kCentiDegToRad = M_PI / 18000.0;

inline std::uint16_t u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::int16_t s16(const std::uint8_t* p) { return static_cast<std::int16_t>(u16(p)); }
inline std::uint32_t u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(u16(p)) | (static_cast<std::uint32_t>(u16(p + 2)) << 16);
}

/// The modulo-65536 sum of `n` bytes: the checksum sent after every ensemble.
inline std::uint16_t checksum(const std::uint8_t* p, std::size_t n) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += p[i];
  }
  return static_cast<std::uint16_t>(sum & 0xFFFF);
}

}  // namespace detail
}  // namespace pd0
}  // namespace protocol
}  // namespace endurance_driver
