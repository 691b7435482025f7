// Byte transports behind one interface, chosen by URI (ROS-free, POSIX):
//   serial:///dev/ttyUSB0?baud=115200&parity=none|even|odd&flow=none|hardware|software&stop=1|2
//   tcp://127.0.0.1:5001?backoff_min=0.1&backoff_max=5     client, reconnects with backoff
//   udp://127.0.0.1:5002?remote=127.0.0.1:5003             binds host:port (default loopback)
//   file:///path/capture.bin?rate=1&baud=115200&loop=0     replay (rate=0: as fast as possible)
// A file starting with the capture magic (see CaptureWriter) is replayed at its recorded
// pace; any other file is raw bytes, paced as if arriving on a `baud` serial line (10 bits per
// byte). `rate` scales the pace.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "endurance_driver/transport/uri.h"

namespace endurance_driver {
namespace transport {

struct TransportStats {
  std::uint64_t bytes_in = 0;
  std::uint64_t bytes_out = 0;
  std::uint64_t reconnects = 0;     ///< successful re-opens after a loss
  std::uint64_t disconnects = 0;    ///< connection losses seen
  std::uint64_t open_failures = 0;  ///< failed open/connect attempts
};

class Transport {
 public:
  enum class Status { kData, kTimeout, kDisconnected, kEndOfFile };
  struct ReadResult {
    Status status = Status::kTimeout;
    std::size_t bytes = 0;
  };

  virtual ~Transport() = default;
  /// Opens the port; throws std::runtime_error with the OS reason. TCP: a failed first
  /// connect is not fatal, read() keeps retrying with backoff.
  virtual void open() = 0;
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  /// Waits at most `timeout` for bytes; never blocks longer. Reconnecting transports try to
  /// reconnect from here when their backoff allows it.
  virtual ReadResult read(std::uint8_t* buffer, std::size_t capacity,
                          std::chrono::milliseconds timeout) = 0;
  /// Writes all bytes or returns false (connection lost / not open).
  virtual bool write(const std::uint8_t* data, std::size_t n) = 0;
  const TransportStats& stats() const { return stats_; }
  const std::string& uri() const { return uri_; }

 protected:
  explicit Transport(std::string uri) : uri_(std::move(uri)) {}
  TransportStats stats_;

 private:
  std::string uri_;
};

/// Builds the transport for `uri` (not opened yet); throws std::invalid_argument naming the
/// bad part of the URI and the allowed values.
std::unique_ptr<Transport> makeTransport(const std::string& uri);

/// Serial port through termios, raw 8 data bits.
class SerialTransport : public Transport {
 public:
  explicit SerialTransport(const Uri& uri);
  ~SerialTransport() override;
  void open() override;
  void close() override;
  bool isOpen() const override { return fd_ >= 0; }
  ReadResult read(std::uint8_t* buffer, std::size_t capacity,
                  std::chrono::milliseconds timeout) override;
  bool write(const std::uint8_t* data, std::size_t n) override;

 private:
  std::string path_;
  int baud_;
  std::string parity_;
  std::string flow_;
  int stop_bits_;
  bool ever_opened_ = false;
  int fd_ = -1;
};

/// TCP client with reconnection (exponential backoff between backoff_min and backoff_max).
class TcpTransport : public Transport {
 public:
  explicit TcpTransport(const Uri& uri);
  ~TcpTransport() override;
  void open() override;
  void close() override;
  bool isOpen() const override { return fd_ >= 0; }
  ReadResult read(std::uint8_t* buffer, std::size_t capacity,
                  std::chrono::milliseconds timeout) override;
  bool write(const std::uint8_t* data, std::size_t n) override;

 private:
  bool tryConnect();
  void lost();
  std::string host_;
  int port_;
  double backoff_min_;  // [s]
  double backoff_max_;  // [s]
  double backoff_;      // [s] current
  std::chrono::steady_clock::time_point next_attempt_{};
  bool ever_connected_ = false;
  bool opened_ = false;
  int fd_ = -1;
};

/// UDP socket bound to host:port; replies go to `remote` or to the last sender.
class UdpTransport : public Transport {
 public:
  explicit UdpTransport(const Uri& uri);
  ~UdpTransport() override;
  void open() override;
  void close() override;
  bool isOpen() const override { return fd_ >= 0; }
  ReadResult read(std::uint8_t* buffer, std::size_t capacity,
                  std::chrono::milliseconds timeout) override;
  bool write(const std::uint8_t* data, std::size_t n) override;
  /// Port actually bound (useful with port 0).
  int localPort() const;

 private:
  std::string host_;
  int port_;
  std::string remote_;
  int fd_ = -1;
  std::vector<std::uint8_t> peer_;  // sockaddr of the last sender
};

/// Replays a file; see the header comment for pacing.
class FileTransport : public Transport {
 public:
  explicit FileTransport(const Uri& uri);
  void open() override;
  void close() override;
  bool isOpen() const override { return in_.is_open(); }
  ReadResult read(std::uint8_t* buffer, std::size_t capacity,
                  std::chrono::milliseconds timeout) override;
  /// Bytes written to a replay go nowhere (counted only).
  bool write(const std::uint8_t* data, std::size_t n) override;

 private:
  bool nextRecord();
  std::string path_;
  double rate_;
  double baud_;
  bool loop_;
  bool timestamped_ = false;
  std::ifstream in_;
  std::vector<std::uint8_t> record_;
  std::size_t record_pos_ = 0;
  double record_time_ = 0.0;  // [s] capture time of the current record
  double first_time_ = 0.0;   // [s] capture time of the first record
  double replayed_bytes_ = 0.0;
  std::chrono::steady_clock::time_point start_{};
  bool started_ = false;
};

/// Writes a timestamped capture that FileTransport replays at its recorded pace.
/// Format: magic "ENDCAP01", then records {uint64 LE t [ns since epoch], uint32 LE length,
/// bytes}.
class CaptureWriter {
 public:
  static constexpr const char* kMagic = "ENDCAP01";
  /// Throws std::runtime_error when the file cannot be created.
  explicit CaptureWriter(const std::string& path);
  void write(double time, const std::uint8_t* data, std::size_t n);  // time [s] since epoch
  void flush() { out_.flush(); }

 private:
  std::ofstream out_;
};

}  // namespace transport
}  // namespace endurance_driver
