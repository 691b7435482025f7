#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "endurance_driver/transport/transport.h"
#include "posix_io.h"

namespace endurance_driver {
namespace transport {

TcpTransport::TcpTransport(const Uri& uri)
    : Transport("tcp://" + uri.host + ":" + std::to_string(uri.port)),
      host_(uri.host),
      port_(uri.port) {
  if (port_ <= 0) {
    throw std::invalid_argument("tcp uri: port must be in [1, 65535]");
  }
  backoff_min_ = uri.getNumber("backoff_min", 0.1, 0.001, 60.0);
  backoff_max_ = uri.getNumber("backoff_max", 5.0, backoff_min_, 600.0);
  backoff_ = backoff_min_;
}

TcpTransport::~TcpTransport() { close(); }

void TcpTransport::open() {
  opened_ = true;
  next_attempt_ = std::chrono::steady_clock::now();
  tryConnect();  // a device not up yet is retried from read()
}

void TcpTransport::close() {
  opened_ = false;
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void TcpTransport::lost() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  ++stats_.disconnects;
  backoff_ = backoff_min_;
  next_attempt_ = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(backoff_));
}

bool TcpTransport::tryConnect() {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  const std::string port = std::to_string(port_);
  bool ok = false;
  if (::getaddrinfo(host_.c_str(), port.c_str(), &hints, &res) == 0) {
    for (addrinfo* a = res; a != nullptr && !ok; a = a->ai_next) {
      const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
      if (fd < 0) {
        continue;
      }
      // Blocking connect with a bound: loopback/LAN devices answer at once or refuse.
      timeval tv{1, 0};
      ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof(tv));
      if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
        ::setsockopt(fd, SOL_SOCKET, SO_KEEPALIVE, &one, sizeof(one));
        fd_ = fd;
        ok = true;
      } else {
        ::close(fd);
      }
    }
    ::freeaddrinfo(res);
  }
  if (ok) {
    if (ever_connected_) {
      ++stats_.reconnects;
    }
    ever_connected_ = true;
    backoff_ = backoff_min_;
    return true;
  }
  ++stats_.open_failures;
  next_attempt_ = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(backoff_));
  backoff_ = std::min(backoff_ * 2.0, backoff_max_);
  return false;
}

Transport::ReadResult TcpTransport::read(std::uint8_t* buffer, std::size_t capacity,
                                         std::chrono::milliseconds timeout) {
  ReadResult r;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  if (fd_ < 0) {
    if (!opened_) {
      r.status = Status::kDisconnected;
      return r;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now < next_attempt_) {
      // Sleep until the next attempt or the deadline, whichever is first.
      const auto wake = std::min(next_attempt_, deadline);
      pollfd none{};
      ::poll(&none, 0,
             static_cast<int>(
                 std::chrono::duration_cast<std::chrono::milliseconds>(wake - now).count()));
    }
    if (std::chrono::steady_clock::now() < next_attempt_ || !tryConnect()) {
      r.status = Status::kDisconnected;
      return r;
    }
  }
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
  r = pollAndRead(fd_, std::max(left, std::chrono::milliseconds(0)), stats_,
                  [&] { return ::recv(fd_, buffer, capacity, MSG_DONTWAIT); });
  if (r.status == Status::kDisconnected) {
    lost();  // orderly close (0 bytes) or error: reconnect after the backoff
  }
  return r;
}

bool TcpTransport::write(const std::uint8_t* data, std::size_t n) {
  std::size_t done = 0;
  while (fd_ >= 0 && done < n) {
    const ssize_t w = ::send(fd_, data + done, n - done, MSG_NOSIGNAL);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
    } else if (w < 0 && errno == EINTR) {
      continue;
    } else {
      lost();
      return false;
    }
  }
  stats_.bytes_out += done;
  return done == n;
}

}  // namespace transport
}  // namespace endurance_driver
