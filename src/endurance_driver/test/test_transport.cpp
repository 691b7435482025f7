#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <pty.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "endurance_driver/transport/transport.h"

namespace endurance_driver {
namespace {

using namespace std::chrono_literals;
using transport::Transport;

// Reads until `want` bytes arrived or a generous guard expires (a hang guard, not a timing test).
std::string readUntil(Transport& t, std::size_t want, std::chrono::seconds guard = 10s) {
  std::string got;
  std::uint8_t buf[256];
  const auto end = std::chrono::steady_clock::now() + guard;
  while (got.size() < want && std::chrono::steady_clock::now() < end) {
    const auto r = t.read(buf, sizeof(buf), 50ms);
    if (r.status == Transport::Status::kData) {
      got.append(reinterpret_cast<char*>(buf), r.bytes);
    } else if (r.status == Transport::Status::kEndOfFile) {
      break;
    }
  }
  return got;
}

TEST(Uri, ParsesEverySchemeAndRejectsBadOnes) {
  const auto s = transport::Uri::parse("serial:///dev/ttyUSB0?baud=115200&parity=none&flow=none");
  EXPECT_EQ(s.scheme, "serial");
  EXPECT_EQ(s.path, "/dev/ttyUSB0");
  EXPECT_EQ(s.get("baud", ""), "115200");
  const auto t = transport::Uri::parse("tcp://127.0.0.1:5001");
  EXPECT_EQ(t.host, "127.0.0.1");
  EXPECT_EQ(t.port, 5001);
  const auto u = transport::Uri::parse("udp://:5002");
  EXPECT_EQ(u.host, "127.0.0.1");  // loopback by default
  const auto f = transport::Uri::parse("file:///tmp/capture.bin?rate=0");
  EXPECT_DOUBLE_EQ(f.getNumber("rate", 1, 0, 10), 0.0);
  for (const char* bad : {"ttyUSB0", "serial://dev/ttyUSB0", "tcp://host", "tcp://h:99999",
                          "ftp://x:1", "file:///x?rate"}) {
    EXPECT_THROW(transport::Uri::parse(bad), std::invalid_argument) << bad;
  }
  try {
    transport::makeTransport("serial:///dev/ttyS0?baud=12345");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("115200"), std::string::npos);
  }
  EXPECT_THROW(transport::makeTransport("serial:///dev/ttyS0?parity=mark"), std::invalid_argument);
  EXPECT_THROW(transport::makeTransport("file:///x?rate=-1"), std::invalid_argument);
}

class Listener {
 public:
  Listener() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
    EXPECT_EQ(::listen(fd_, 4), 0);
    socklen_t len = sizeof(a);
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~Listener() { ::close(fd_); }
  int accept() { return ::accept(fd_, nullptr, nullptr); }
  int port() const { return port_; }

 private:
  int fd_;
  int port_;
};

TEST(TcpTransport, ReconnectsAfterTheServerCutsTheConnectionAndLosesNothingAfter) {
  Listener server;
  auto t = transport::makeTransport("tcp://127.0.0.1:" + std::to_string(server.port()) +
                                    "?backoff_min=0.02&backoff_max=0.2");
  t->open();
  std::thread device([&server] {
    int c = server.accept();
    ::send(c, "hello", 5, 0);
    ::close(c);  // cut mid-stream
    c = server.accept();
    ::send(c, "world", 5, 0);
    char buf[8] = {};
    ::recv(c, buf, 3, MSG_WAITALL);  // the driver's command after the reconnect
    const std::string cmd(buf, 3);
    ::send(c, cmd == "cmd" ? "!" : "?", 1, 0);
    ::close(c);
  });
  EXPECT_EQ(readUntil(*t, 5), "hello");
  const std::string second = readUntil(*t, 5);
  EXPECT_EQ(second, "world");
  EXPECT_TRUE(t->write(reinterpret_cast<const std::uint8_t*>("cmd"), 3));
  EXPECT_EQ(readUntil(*t, 1), "!");
  device.join();
  EXPECT_EQ(t->stats().reconnects, 1u);
  EXPECT_GE(t->stats().disconnects, 1u);
  EXPECT_EQ(t->stats().bytes_in, 11u);
  EXPECT_EQ(t->stats().bytes_out, 3u);
}

TEST(TcpTransport, DeviceNotUpYetIsRetriedWithBackoff) {
  int port = 0;
  {
    Listener probe;  // find a free port, then close it
    port = probe.port();
  }
  auto t = transport::makeTransport("tcp://127.0.0.1:" + std::to_string(port) +
                                    "?backoff_min=0.01&backoff_max=0.05");
  t->open();
  EXPECT_FALSE(t->isOpen());
  std::uint8_t buf[8];
  EXPECT_EQ(t->read(buf, sizeof(buf), 20ms).status, Transport::Status::kDisconnected);
  EXPECT_GE(t->stats().open_failures, 1u);
}

TEST(UdpTransport, ReceivesDatagramsAndRepliesToTheSender) {
  transport::UdpTransport t(transport::Uri::parse("udp://127.0.0.1:0"));
  t.open();
  ASSERT_GT(t.localPort(), 0);
  const int c = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(t.localPort()));
  const std::string msg = "$PSIMSSB,...*00\r\n";
  ASSERT_EQ(::sendto(c, msg.data(), msg.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof(a)),
            static_cast<ssize_t>(msg.size()));
  EXPECT_EQ(readUntil(t, msg.size()), msg);
  EXPECT_TRUE(t.write(reinterpret_cast<const std::uint8_t*>("ack"), 3));
  char buf[8] = {};
  EXPECT_EQ(::recv(c, buf, sizeof(buf), 0), 3);
  EXPECT_EQ(std::string(buf, 3), "ack");
  ::close(c);
}

TEST(SerialTransport, ReadsAndWritesThroughAPty) {
  int master = -1;
  int slave = -1;
  char name[256] = {};
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  auto t = transport::makeTransport(std::string("serial://") + name +
                                    "?baud=9600&parity=even&flow=none");
  t->open();
  ASSERT_TRUE(t->isOpen());
  const std::string line = "012.345m\r\n";
  ASSERT_EQ(::write(master, line.data(), line.size()), static_cast<ssize_t>(line.size()));
  EXPECT_EQ(readUntil(*t, line.size()), line);
  EXPECT_TRUE(t->write(reinterpret_cast<const std::uint8_t*>("g r0x32\r"), 8));
  char buf[16] = {};
  std::size_t got = 0;
  while (got < 8) {
    const ssize_t n = ::read(master, buf + got, sizeof(buf) - got);
    ASSERT_GT(n, 0);
    got += static_cast<std::size_t>(n);
  }
  EXPECT_EQ(std::string(buf, 8), "g r0x32\r");
  ::close(slave);
  ::close(master);  // the "device" goes away
  std::uint8_t b[8];
  Transport::Status st = Transport::Status::kTimeout;
  for (int i = 0; i < 20 && st == Transport::Status::kTimeout; ++i) {
    st = t->read(b, sizeof(b), 50ms).status;
  }
  EXPECT_EQ(st, Transport::Status::kDisconnected);
  EXPECT_EQ(t->stats().disconnects, 1u);
}

TEST(SerialTransport, MissingDeviceFailsWithTheOsReason) {
  auto t = transport::makeTransport("serial:///dev/does_not_exist_endurance");
  try {
    t->open();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos);
  }
}

TEST(FileTransport, RawReplayAsFastAsPossibleThenEof) {
  const std::string path = ::testing::TempDir() + "/endurance_raw.bin";
  std::string content;
  for (int i = 0; i < 2000; ++i) {
    content += static_cast<char>(i * 7);
  }
  std::ofstream(path, std::ios::binary) << content;
  auto t = transport::makeTransport("file://" + path + "?rate=0");
  t->open();
  EXPECT_EQ(readUntil(*t, content.size() + 1), content);
  std::uint8_t b[4];
  EXPECT_EQ(t->read(b, 4, 1ms).status, Transport::Status::kEndOfFile);
}

TEST(FileTransport, TimestampedCaptureKeepsRecordsAndWaitsForTheirTime) {
  const std::string path = ::testing::TempDir() + "/endurance_capture.bin";
  {
    transport::CaptureWriter w(path);
    w.write(1000.0, reinterpret_cast<const std::uint8_t*>("abc"), 3);
    w.write(1030.0, reinterpret_cast<const std::uint8_t*>("def"), 3);  // 30 s later
  }
  {
    auto fast = transport::makeTransport("file://" + path + "?rate=0");
    fast->open();
    EXPECT_EQ(readUntil(*fast, 6), "abcdef");
  }
  auto paced = transport::makeTransport("file://" + path + "?rate=1");
  paced->open();
  std::uint8_t b[8];
  auto r = paced->read(b, sizeof(b), 10ms);
  ASSERT_EQ(r.status, Transport::Status::kData);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(b), r.bytes), "abc");
  // The next record is due 30 s after the first one.
  EXPECT_EQ(paced->read(b, sizeof(b), 10ms).status, Transport::Status::kTimeout);
}

}  // namespace
}  // namespace endurance_driver
