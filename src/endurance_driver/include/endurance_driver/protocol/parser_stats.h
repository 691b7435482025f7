// Counters shared by every streaming protocol parser of the package.
#pragma once

#include <cstdint>

namespace endurance_driver {
namespace protocol {

/// Framing/validation counters. They only ever grow, so a driver can publish deltas.
struct ParserStats {
  std::uint64_t frames_ok = 0;          ///< frames that passed every check and were decoded
  std::uint64_t checksum_failures = 0;  ///< complete frames whose checksum did not match
  std::uint64_t resyncs = 0;            ///< times the framer had to hunt for a new frame start
  std::uint64_t bytes_discarded = 0;    ///< bytes thrown away while hunting or in bad frames
  std::uint64_t truncated = 0;          ///< frames cut short by the start of a new frame / EOF
  std::uint64_t malformed = 0;          ///< frames with a valid envelope but unparsable content
};

}  // namespace protocol
}  // namespace endurance_driver
