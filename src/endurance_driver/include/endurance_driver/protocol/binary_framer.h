// Framer shared by the binary protocols (MIP, PD0); line_framer.h is its ASCII counterpart.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>

#include "endurance_driver/protocol/byte_buffer.h"
#include "endurance_driver/protocol/parser_stats.h"

namespace endurance_driver {
namespace protocol {

/// Splits a byte stream into frames that start with two sync bytes and carry their length in
/// a fixed-size header. It owns the buffer, the search for the sync pair, the wait for the
/// length the header claims and the ParserStats bookkeeping:
///   * garbage before a sync pair is discarded, one resync per run of garbage;
///   * a frame whose checksum fails (or whose content the protocol cannot decode) drops only
///     its first sync byte, so a good frame starting inside the bad span is still found; when
///     one is, the "bad" frame was in fact cut short by it and is counted truncated instead;
///   * at the end of the stream a torn last frame counts as truncated once, and the bytes
///     after its sync pair are still searched for complete frames.
///
/// `Format` is the protocol:
///   static constexpr std::uint8_t kSync1, kSync2;   the two sync bytes
///   static constexpr std::size_t kHeaderLength;     bytes needed to read the frame length
///   std::size_t frameLength(const std::uint8_t* frame, std::size_t available) const;
///       total frame length in bytes (sync to checksum) from the header, or 0 when the header
///       cannot start a frame (the framer drops the first sync byte and searches on);
///       `available` >= kHeaderLength bytes are readable, so a format may reject a bogus
///       header before the length it claims has arrived;
///   bool checksumOk(const std::uint8_t* frame, std::size_t length) const;
template <typename Format>
class BinaryFramer {
 public:
  explicit BinaryFramer(Format format = Format()) : format_(std::move(format)) {}

  /// Appends bytes and calls `on_frame(frame, length)` for every complete frame whose checksum
  /// matches, while the bytes are still buffered. `on_frame` returns false when it cannot
  /// decode the frame (counted malformed and searched through like a checksum failure);
  /// frames_ok counts the frames it accepted.
  template <typename OnFrame>
  void feed(const std::uint8_t* data, std::size_t n, ParserStats& stats, OnFrame&& on_frame) {
    buf_.append(data, n);
    parse(stats, false, on_frame);
  }

  /// End of stream: frames complete in the buffer are handed over, the rest is discarded.
  template <typename OnFrame>
  void finish(ParserStats& stats, OnFrame&& on_frame) {
    parse(stats, true, on_frame);
    stats.bytes_discarded += buf_.size();
    buf_.clear();
    torn_remaining_ = 0;
  }

 private:
  template <typename OnFrame>
  void parse(ParserStats& stats, bool flushing, OnFrame& on_frame) {
    while (buf_.size() >= 2) {
      const std::uint8_t* p = buf_.data();
      if (p[0] != Format::kSync1 || p[1] != Format::kSync2) {
        // Hunt for the next sync pair; count the run of garbage once.
        std::size_t skip = 1;
        while (skip + 1 < buf_.size() &&
               !(p[skip] == Format::kSync1 && p[skip + 1] == Format::kSync2)) {
          ++skip;
        }
        if (skip + 1 >= buf_.size()) {
          // Keep a trailing first sync byte: it may start the next frame.
          skip = p[buf_.size() - 1] == Format::kSync1 ? buf_.size() - 1 : buf_.size();
        }
        if (!hunting_) {
          ++stats.resyncs;
          hunting_ = true;
        }
        drop(skip, stats);
        continue;
      }
      if (buf_.size() < Format::kHeaderLength) {
        if (!flushing) {
          return;  // wait for the header
        }
        tornAtEnd(buf_.size(), stats);
        continue;
      }
      const std::size_t length = format_.frameLength(p, buf_.size());
      if (length == 0) {
        // Not a plausible header: a sync pair inside junk or data.
        hunting_ = false;
        drop(1, stats);
        continue;
      }
      if (buf_.size() < length) {
        if (!flushing) {
          return;  // wait for the rest of the frame
        }
        tornAtEnd(length, stats);
        continue;
      }
      const bool sum_ok = format_.checksumOk(p, length);
      if (!sum_ok || !on_frame(p, length)) {
        if (!sum_ok) {
          ++stats.checksum_failures;
        } else {
          ++stats.malformed;
        }
        // Drop only the first sync byte: a good frame may start inside this bad one.
        hunting_ = false;
        drop(1, stats);
        suspect_remaining_ = length - 1;
        continue;
      }
      if (suspect_remaining_ > 0) {
        // The previous "bad checksum" frame was in fact cut short by this good one.
        if (stats.checksum_failures > 0) {
          --stats.checksum_failures;
        }
        ++stats.truncated;
        suspect_remaining_ = 0;
      }
      hunting_ = false;
      ++stats.frames_ok;
      buf_.consume(length);
    }
  }

  // End of stream inside a frame that claims `claimed` bytes: count it once, then look for
  // frames inside it.
  void tornAtEnd(std::size_t claimed, ParserStats& stats) {
    if (torn_remaining_ == 0) {
      ++stats.truncated;
      torn_remaining_ = claimed;
    }
    hunting_ = false;
    drop(1, stats);
  }

  void drop(std::size_t k, ParserStats& stats) {
    stats.bytes_discarded += k;
    suspect_remaining_ = suspect_remaining_ > k ? suspect_remaining_ - k : 0;
    torn_remaining_ = torn_remaining_ > k ? torn_remaining_ - k : 0;
    buf_.consume(k);
  }

  Format format_;
  ByteBuffer buf_;
  bool hunting_ = false;               // inside a run of garbage (its resync is counted)
  std::size_t suspect_remaining_ = 0;  // bytes left in the span of the last failed frame
  std::size_t torn_remaining_ = 0;     // bytes left in the span of the torn last frame
};

}  // namespace protocol
}  // namespace endurance_driver
