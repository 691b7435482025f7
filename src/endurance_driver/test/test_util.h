// Helpers shared by the protocol tests: data files and the common robustness checks
// (clean stream, byte-by-byte feed, garbage between frames, bit flips, truncation).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "endurance_driver/protocol/parser_stats.h"

namespace endurance_driver {
namespace test {

using Bytes = std::vector<std::uint8_t>;

inline std::string dataPath(const std::string& rel) {
  return std::string(TEST_DATA_DIR) + "/" + rel;
}

inline Bytes readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  EXPECT_TRUE(f.good()) << "cannot open " << path;
  return Bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

inline Bytes toBytes(const std::string& s) { return Bytes(s.begin(), s.end()); }

/// Decodes `stream` fed in chunks of `chunk` bytes and returns every decoded message
/// re-encoded by the protocol's encoder (so the result can be compared with the frames).
using Codec = std::function<std::vector<std::string>(const Bytes& stream, std::size_t chunk,
                                                     protocol::ParserStats* stats)>;

struct RobustnessOptions {
  bool has_checksum = true;            ///< a bit flip must be detected, not decoded as a value
  bool newline_after_garbage = false;  ///< protocols without a start character need it
  bool garbage_printable = false;      ///< keep garbage in the printable range
};

inline Bytes garbage(std::mt19937& rng, std::size_t n, const RobustnessOptions& o) {
  Bytes g;
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> printable('A', 'Z');
  for (std::size_t i = 0; i < n; ++i) {
    g.push_back(static_cast<std::uint8_t>(o.garbage_printable ? printable(rng) : byte(rng)));
  }
  if (o.newline_after_garbage) {
    g.push_back('\n');
  }
  return g;
}

/// Runs the common checks; `frames` are valid encoded frames of the protocol.
inline void runRobustness(const std::vector<std::string>& frames, const Codec& codec,
                          const RobustnessOptions& o) {
  ASSERT_GE(frames.size(), 4u);
  Bytes clean;
  for (const auto& f : frames) {
    clean.insert(clean.end(), f.begin(), f.end());
  }
  {
    SCOPED_TRACE("clean stream, one chunk");
    protocol::ParserStats s;
    EXPECT_EQ(codec(clean, clean.size(), &s), frames);
    EXPECT_EQ(s.frames_ok, frames.size());
    EXPECT_EQ(s.checksum_failures, 0u);
    EXPECT_EQ(s.bytes_discarded, 0u);
  }
  {
    SCOPED_TRACE("clean stream, byte by byte");
    protocol::ParserStats s;
    EXPECT_EQ(codec(clean, 1, &s), frames);
  }
  std::mt19937 rng(42);
  {
    SCOPED_TRACE("garbage between every frame");
    Bytes dirty;
    for (const auto& f : frames) {
      const Bytes g = garbage(rng, 1 + rng() % 40, o);
      dirty.insert(dirty.end(), g.begin(), g.end());
      dirty.insert(dirty.end(), f.begin(), f.end());
    }
    protocol::ParserStats s;
    EXPECT_EQ(codec(dirty, 7, &s), frames);
    EXPECT_GT(s.bytes_discarded, 0u);
  }
  for (std::size_t k : {std::size_t{0}, frames.size() / 2, frames.size() - 2}) {
    SCOPED_TRACE("bit flips in frame " + std::to_string(k));
    for (std::size_t bit = 0; bit < frames[k].size() * 8; bit += 5) {
      std::string bad = frames[k];
      bad[bit / 8] = static_cast<char>(bad[bit / 8] ^ (1 << (bit % 8)));
      Bytes stream;
      for (std::size_t i = 0; i < frames.size(); ++i) {
        const std::string& f = i == k ? bad : frames[i];
        stream.insert(stream.end(), f.begin(), f.end());
      }
      protocol::ParserStats s;
      const auto got = codec(stream, 13, &s);
      // Every other frame survives, in order.
      std::vector<std::string> others;
      for (std::size_t i = 0; i < frames.size(); ++i) {
        if (i != k) {
          others.push_back(frames[i]);
        }
      }
      if (o.has_checksum) {
        // Either the frame is rejected, or the flip hit a byte outside the checked content
        // (a terminator with another terminator present) and the frame is intact.
        EXPECT_TRUE(got == others || got == frames) << "bit " << bit;
        EXPECT_GE(s.checksum_failures + s.malformed + s.truncated + s.resyncs, 1u);
      } else {
        // Without a checksum a flipped digit may still decode (to another value) but it must
        // not cost any neighbour.
        std::size_t matched = 0;
        std::size_t j = 0;
        for (const auto& want : others) {
          std::size_t k = j;
          while (k < got.size() && got[k] != want) {
            ++k;
          }
          if (k < got.size()) {
            ++matched;
            j = k + 1;
          }
        }
        EXPECT_EQ(matched, others.size()) << "bit " << bit;
      }
    }
  }
  {
    SCOPED_TRACE("truncated frame followed by a good one");
    const std::size_t k = frames.size() / 2;
    Bytes stream;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::string f = i == k ? frames[i].substr(0, frames[i].size() / 2) : frames[i];
      stream.insert(stream.end(), f.begin(), f.end());
    }
    protocol::ParserStats s;
    auto got = codec(stream, 64, &s);
    std::vector<std::string> others;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (i != k) {
        others.push_back(frames[i]);
      }
    }
    if (o.has_checksum) {
      EXPECT_EQ(got, others);
    } else {
      EXPECT_GE(got.size(), others.size() - 1);
    }
    EXPECT_GE(s.truncated + s.checksum_failures + s.malformed + s.resyncs, 1u);
  }
  {
    SCOPED_TRACE("stream ends inside a frame");
    Bytes stream = clean;
    stream.resize(clean.size() - frames.back().size() / 2);
    protocol::ParserStats s;
    auto got = codec(stream, 64, &s);
    EXPECT_EQ(got.size(), frames.size() - 1);
    EXPECT_EQ(s.truncated, 1u);
  }
}

}  // namespace test
}  // namespace endurance_driver
