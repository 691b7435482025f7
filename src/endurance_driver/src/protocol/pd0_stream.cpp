// Streaming PD0 parser: the PD0 framing rules for BinaryFramer (header plausibility, length,
// checksum) and the decode of each verified ensemble.
#include "endurance_driver/protocol/pd0.h"

#include "pd0_bytes.h"

namespace endurance_driver {
namespace protocol {
namespace pd0 {

using detail::checksum;
using detail::u16;

std::size_t FrameFormat::frameLength(const std::uint8_t* p, std::size_t available) const {
  const std::size_t nbytes = u16(p + 2);
  const std::size_t num_types = p[5];
  if (nbytes < 6 + 2 * num_types || num_types == 0 || num_types > kMaxDataTypes ||
      nbytes > max_ensemble_bytes_) {
    return 0;
  }
  // Reject a bogus header (a 0x7F7F pair inside junk) as early as the bytes allow, rather
  // than waiting for the length it claims: offsets must increase inside the ensemble and
  // the first data type must be the fixed leader.
  bool bogus = false;
  const std::size_t header_len = 6 + 2 * num_types;
  if (available >= header_len) {
    std::size_t prev = 0;
    for (std::size_t i = 0; i < num_types && !bogus; ++i) {
      const std::size_t off = u16(p + 6 + 2 * i);
      bogus = off < header_len || off + 2 > nbytes || off <= prev;
      prev = off;
    }
    const std::size_t first = u16(p + 6);
    if (!bogus && available >= first + 2) {
      bogus = u16(p + first) != kFixedLeaderId;
    }
  }
  return bogus ? 0 : nbytes + 2;
}

bool FrameFormat::checksumOk(const std::uint8_t* frame, std::size_t length) const {
  return checksum(frame, length - 2) == u16(frame + length - 2);
}

namespace {

bool decodeInto(const std::uint8_t* frame, std::size_t length, std::vector<Ensemble>& out) {
  Ensemble ens;
  if (!decodeEnsemble(frame, length - 2, ens, nullptr)) {
    return false;
  }
  out.push_back(std::move(ens));
  return true;
}

}  // namespace

void Pd0Parser::feed(const std::uint8_t* data, std::size_t n, std::vector<Ensemble>& out) {
  framer_.feed(data, n, stats_, [&out](const std::uint8_t* frame, std::size_t length) {
    return decodeInto(frame, length, out);
  });
}

void Pd0Parser::finish(std::vector<Ensemble>& out) {
  framer_.finish(stats_, [&out](const std::uint8_t* frame, std::size_t length) {
    return decodeInto(frame, length, out);
  });
}

}  // namespace pd0
}  // namespace protocol
}  // namespace endurance_driver
