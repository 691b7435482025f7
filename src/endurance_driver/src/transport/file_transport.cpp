#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "endurance_driver/transport/transport.h"

namespace endurance_driver {
namespace transport {

namespace {

constexpr std::size_t kMagicLength = 8;
constexpr std::size_t kRawRecord = 256;  // [B] chunk size of a raw-file replay
constexpr std::uint32_t kMaxRecord = 1u << 24;

std::uint64_t readLe(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) {
    v = (v << 8) | p[i];
  }
  return v;
}

}  // namespace

FileTransport::FileTransport(const Uri& uri) : Transport("file://" + uri.path), path_(uri.path) {
  rate_ = uri.getNumber("rate", 1.0, 0.0, 1000.0);
  baud_ = uri.getNumber("baud", 115200, 300, 1e8);
  loop_ = uri.getNumber("loop", 0, 0, 1) != 0.0;
}

void FileTransport::open() {
  close();
  in_.open(path_, std::ios::binary);
  if (!in_.is_open()) {
    ++stats_.open_failures;
    throw std::runtime_error("file " + path_ + ": cannot open: " + std::strerror(errno));
  }
  char magic[kMagicLength] = {};
  in_.read(magic, kMagicLength);
  timestamped_ = in_.gcount() == static_cast<std::streamsize>(kMagicLength) &&
                 std::memcmp(magic, CaptureWriter::kMagic, kMagicLength) == 0;
  if (!timestamped_) {
    in_.clear();
    in_.seekg(0);
  }
  started_ = false;
  record_.clear();
  record_pos_ = 0;
  replayed_bytes_ = 0.0;
}

void FileTransport::close() {
  if (in_.is_open()) {
    in_.close();
  }
}

bool FileTransport::nextRecord() {
  record_pos_ = 0;
  if (timestamped_) {
    std::uint8_t head[12];
    in_.read(reinterpret_cast<char*>(head), sizeof(head));
    if (in_.gcount() != static_cast<std::streamsize>(sizeof(head))) {
      return false;
    }
    record_time_ = static_cast<double>(readLe(head, 8)) * 1e-9;
    const auto len = static_cast<std::uint32_t>(readLe(head + 8, 4));
    if (len > kMaxRecord) {
      return false;  // corrupt capture: stop rather than allocate wildly
    }
    record_.resize(len);
    in_.read(reinterpret_cast<char*>(record_.data()), len);
    record_.resize(static_cast<std::size_t>(in_.gcount()));
  } else {
    record_.resize(kRawRecord);
    in_.read(reinterpret_cast<char*>(record_.data()), kRawRecord);
    record_.resize(static_cast<std::size_t>(in_.gcount()));
    // Raw bytes: the pace of a serial line, 10 bits per byte.
    record_time_ = replayed_bytes_ * 10.0 / baud_;
    replayed_bytes_ += static_cast<double>(record_.size());
  }
  if (!started_) {
    first_time_ = record_time_;
    start_ = std::chrono::steady_clock::now();
    started_ = true;
  }
  return !record_.empty();
}

Transport::ReadResult FileTransport::read(std::uint8_t* buffer, std::size_t capacity,
                                          std::chrono::milliseconds timeout) {
  ReadResult r;
  if (!in_.is_open()) {
    r.status = Status::kDisconnected;
    return r;
  }
  if (record_pos_ >= record_.size() && !nextRecord()) {
    if (loop_) {
      open();
      if (!nextRecord()) {
        r.status = Status::kEndOfFile;
        return r;
      }
    } else {
      r.status = Status::kEndOfFile;
      return r;
    }
  }
  if (rate_ > 0.0) {
    const auto due =
        start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>((record_time_ - first_time_) / rate_));
    const auto now = std::chrono::steady_clock::now();
    if (due > now) {
      const auto wait = std::min<std::chrono::steady_clock::duration>(due - now, timeout);
      std::this_thread::sleep_for(wait);
      if (std::chrono::steady_clock::now() < due) {
        return r;  // timeout before the record is due
      }
    }
  }
  const std::size_t n = std::min(capacity, record_.size() - record_pos_);
  std::memcpy(buffer, record_.data() + record_pos_, n);
  record_pos_ += n;
  r.status = Status::kData;
  r.bytes = n;
  stats_.bytes_in += n;
  return r;
}

bool FileTransport::write(const std::uint8_t* /*data*/, std::size_t n) {
  stats_.bytes_out += n;
  return true;
}

CaptureWriter::CaptureWriter(const std::string& path) : out_(path, std::ios::binary) {
  if (!out_) {
    throw std::runtime_error("capture " + path + ": cannot create: " + std::strerror(errno));
  }
  out_.write(kMagic, kMagicLength);
}

void CaptureWriter::write(double time, const std::uint8_t* data, std::size_t n) {
  std::uint8_t head[12];
  const auto ns = static_cast<std::uint64_t>(time * 1e9);
  for (int i = 0; i < 8; ++i) {
    head[i] = static_cast<std::uint8_t>(ns >> (8 * i));
  }
  for (int i = 0; i < 4; ++i) {
    head[8 + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(n) >> (8 * i));
  }
  out_.write(reinterpret_cast<const char*>(head), sizeof(head));
  out_.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(n));
}

}  // namespace transport
}  // namespace endurance_driver
