// Streaming PD0 framer: sync on 0x7F7F, header plausibility, length, checksum, resync.
#include "endurance_driver/protocol/pd0.h"

#include "pd0_bytes.h"

namespace endurance_driver {
namespace protocol {
namespace pd0 {

using detail::checksum;
using detail::u16;

void Pd0Parser::finish(std::vector<Ensemble>& out) {
  parse(out, true);
  stats_.bytes_discarded += buf_.size();
  buf_.clear();
  torn_remaining_ = 0;
}

void Pd0Parser::feed(const std::uint8_t* data, std::size_t n, std::vector<Ensemble>& out) {
  buf_.append(data, n);
  parse(out, false);
}

void Pd0Parser::parse(std::vector<Ensemble>& out, bool flushing) {
  auto drop = [this](std::size_t k) {
    stats_.bytes_discarded += k;
    suspect_remaining_ = suspect_remaining_ > k ? suspect_remaining_ - k : 0;
    torn_remaining_ = torn_remaining_ > k ? torn_remaining_ - k : 0;
    buf_.consume(k);
  };
  while (buf_.size() >= 2) {
    const std::uint8_t* p = buf_.data();
    if (p[0] != 0x7F || p[1] != 0x7F) {
      std::size_t skip = 1;
      while (skip + 1 < buf_.size() && !(p[skip] == 0x7F && p[skip + 1] == 0x7F)) {
        ++skip;
      }
      if (skip + 1 >= buf_.size()) {
        skip = p[buf_.size() - 1] == 0x7F ? buf_.size() - 1 : buf_.size();
      }
      if (!hunting_) {
        ++stats_.resyncs;
        hunting_ = true;
      }
      drop(skip);
      continue;
    }
    auto tornAtEnd = [this, &drop](std::size_t claimed) {
      // End of stream inside a frame: count it once, then look for frames inside it.
      if (torn_remaining_ == 0) {
        ++stats_.truncated;
        torn_remaining_ = claimed;
      }
      hunting_ = false;
      drop(1);
    };
    if (buf_.size() < 6) {
      if (!flushing) {
        return;
      }
      tornAtEnd(buf_.size());
      continue;
    }
    const std::size_t nbytes = u16(p + 2);
    const std::size_t num_types = p[5];
    if (nbytes < 6 + 2 * num_types || num_types == 0 || num_types > kMaxDataTypes ||
        nbytes > max_ensemble_bytes_) {
      // Not a plausible header: a 0x7F7F pair inside junk or data.
      hunting_ = false;
      drop(1);
      continue;
    }
    // Reject a bogus header (a 0x7F7F pair inside junk) as early as the bytes allow, rather
    // than waiting for the length it claims: offsets must increase inside the ensemble and
    // the first data type must be the fixed leader.
    bool bogus = false;
    const std::size_t header_len = 6 + 2 * num_types;
    if (buf_.size() >= header_len) {
      std::size_t prev = 0;
      for (std::size_t i = 0; i < num_types && !bogus; ++i) {
        const std::size_t off = u16(p + 6 + 2 * i);
        bogus = off < header_len || off + 2 > nbytes || off <= prev;
        prev = off;
      }
      const std::size_t first = u16(p + 6);
      if (!bogus && buf_.size() >= first + 2) {
        bogus = u16(p + first) != kFixedLeaderId;
      }
    }
    if (bogus) {
      hunting_ = false;
      drop(1);
      continue;
    }
    if (buf_.size() < nbytes + 2) {
      if (!flushing) {
        return;  // wait for the rest of the ensemble
      }
      tornAtEnd(nbytes + 2);
      continue;
    }
    const bool sum_ok = checksum(p, nbytes) == u16(p + nbytes);
    Ensemble ens;
    std::string why;
    if (!sum_ok || !decodeEnsemble(p, nbytes, ens, &why)) {
      if (!sum_ok) {
        ++stats_.checksum_failures;
      } else {
        ++stats_.malformed;
      }
      hunting_ = false;
      drop(1);
      suspect_remaining_ = nbytes + 1;
      continue;
    }
    if (suspect_remaining_ > 0) {
      if (stats_.checksum_failures > 0) {
        --stats_.checksum_failures;
      }
      ++stats_.truncated;
      suspect_remaining_ = 0;
    }
    hunting_ = false;
    ++stats_.frames_ok;
    out.push_back(std::move(ens));
    buf_.consume(nbytes + 2);
  }
}

}  // namespace pd0
}  // namespace protocol
}  // namespace endurance_driver
