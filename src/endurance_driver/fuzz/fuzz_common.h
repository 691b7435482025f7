// Shared helpers of the libFuzzer targets: the input is split into chunks whose sizes come from
// the input itself, so the framers see every way a stream can be cut by read().
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace endurance_driver {
namespace fuzz {

/// Calls feed(ptr, len) on successive chunks; the first byte seeds the chunk sizes (1..64).
template <typename Feed>
void feedChunked(const std::uint8_t* data, std::size_t size, Feed feed) {
  if (size == 0) {
    return;
  }
  std::uint32_t state = data[0] | 1u;
  std::size_t pos = 1;
  while (pos < size) {
    state = state * 1103515245u + 12345u;
    std::size_t chunk = 1 + ((state >> 16) % 64);
    if (chunk > size - pos) {
      chunk = size - pos;
    }
    feed(data + pos, chunk);
    pos += chunk;
  }
}

/// Invariant check that survives NDEBUG: a violated invariant is a finding.
inline void check(bool ok) {
  if (!ok) {
    std::abort();
  }
}

}  // namespace fuzz
}  // namespace endurance_driver
