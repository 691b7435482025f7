#include "endurance_driver/protocol/line_framer.h"

namespace endurance_driver {
namespace protocol {

void LineFramer::reset() {
  line_.clear();
  in_line_ = false;
  hunting_counted_ = false;
}

void LineFramer::dropLine(ParserStats& stats, bool truncated) {
  if (!line_.empty()) {
    stats.bytes_discarded += line_.size();
    if (truncated) {
      ++stats.truncated;
    }
  }
  line_.clear();
  in_line_ = false;
}

void LineFramer::finish(ParserStats& stats) { dropLine(stats, true); }

void LineFramer::feed(const std::uint8_t* data, std::size_t n, ParserStats& stats,
                      const LineHandler& handler) {
  for (std::size_t i = 0; i < n; ++i) {
    const char c = static_cast<char>(data[i]);
    const bool terminator = (c == '\r' || c == '\n');
    const bool printable = (data[i] >= 0x20 && data[i] <= 0x7E) || c == '\t';
    if (!printable && !terminator) {
      // No ASCII protocol here has control or 8-bit characters inside a line: such a byte
      // is line noise. It ends the line it falls into (which is dropped) so that the bytes
      // after it can still form a good line.
      if (!line_.empty()) {
        stats.bytes_discarded += line_.size();
        ++stats.malformed;
        line_.clear();
      }
      in_line_ = false;
      ++stats.bytes_discarded;
      if (!hunting_counted_) {
        ++stats.resyncs;
        hunting_counted_ = true;
      }
      continue;
    }
    if (start_char_ != '\0') {
      if (c == start_char_) {
        if (in_line_) {
          // A new frame starts before the previous one ended: the previous one is torn.
          dropLine(stats, true);
          ++stats.resyncs;
        }
        in_line_ = true;
        hunting_counted_ = false;
        line_.push_back(c);
        continue;
      }
      if (!in_line_) {
        if (!terminator) {
          ++stats.bytes_discarded;
          if (!hunting_counted_) {
            ++stats.resyncs;
            hunting_counted_ = true;
          }
        }
        continue;
      }
    }
    if (terminator) {
      if (!line_.empty()) {
        handler(line_);
        hunting_counted_ = false;
      }
      line_.clear();
      in_line_ = false;
      continue;
    }
    in_line_ = true;
    line_.push_back(c);
    if (line_.size() > max_length_) {
      dropLine(stats, true);
      ++stats.resyncs;
      // Without a start char the tail of the over-long line still arrives; it is handed over
      // as its own line and rejected by the protocol, which is harmless.
    }
  }
}

}  // namespace protocol
}  // namespace endurance_driver
