// Line framer shared by the ASCII protocols (Digiquartz, $PSIMSSB, PA500, sonde, Copley).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "endurance_driver/protocol/parser_stats.h"

namespace endurance_driver {
namespace protocol {

/// Splits a byte stream into lines terminated by CR and/or LF (empty lines are skipped).
///
/// With a start character (e.g. '$' for NMEA, '*' for Digiquartz) bytes outside a line are
/// discarded and counted, a start character inside a line cuts the partial line (counted as
/// truncated) and begins a new one, so a torn line never swallows the following good one.
/// Without a start character every non-empty line is handed over and the protocol decides.
/// Lines longer than `max_length` are dropped (counted truncated) and the framer resyncs.
/// A control or 8-bit byte (anything but printable ASCII, tab, CR, LF) is line noise: it is
/// discarded and ends the line it falls into, so a corrupted terminator costs one line only.
class LineFramer {
 public:
  using LineHandler = std::function<void(std::string_view line)>;

  LineFramer(char start_char, std::size_t max_length)
      : start_char_(start_char), max_length_(max_length) {}

  /// Feeds bytes; calls `handler` for each complete line (terminators removed, start char kept).
  void feed(const std::uint8_t* data, std::size_t n, ParserStats& stats,
            const LineHandler& handler);

  /// End of stream: a pending partial line is counted as truncated and dropped.
  void finish(ParserStats& stats);

  void reset();

 private:
  void dropLine(ParserStats& stats, bool truncated);

  char start_char_;
  std::size_t max_length_;
  std::string line_;
  bool in_line_ = false;
  bool hunting_counted_ = false;  // one resync per run of garbage, not per byte
};

}  // namespace protocol
}  // namespace endurance_driver
