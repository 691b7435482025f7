#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "endurance_driver/transport/transport.h"
#include "posix_io.h"

namespace endurance_driver {
namespace transport {

namespace {

bool resolveUdp(const std::string& host, int port, sockaddr_storage* out, socklen_t* len) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  if (::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &res) != 0 ||
      res == nullptr) {
    return false;
  }
  std::memcpy(out, res->ai_addr, res->ai_addrlen);
  *len = res->ai_addrlen;
  ::freeaddrinfo(res);
  return true;
}

}  // namespace

UdpTransport::UdpTransport(const Uri& uri)
    : Transport("udp://" + uri.host + ":" + std::to_string(uri.port)),
      host_(uri.host),
      port_(uri.port),
      remote_(uri.get("remote", "")) {
  if (!remote_.empty() && remote_.rfind(':') == std::string::npos) {
    throw std::invalid_argument("udp uri: remote='" + remote_ + "' must be host:port");
  }
}

UdpTransport::~UdpTransport() { close(); }

void UdpTransport::open() {
  close();
  sockaddr_storage addr{};
  socklen_t len = 0;
  if (!resolveUdp(host_, port_, &addr, &len)) {
    ++stats_.open_failures;
    throw std::runtime_error("udp: cannot resolve bind address '" + host_ + "'");
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    ++stats_.open_failures;
    throw std::runtime_error(std::string("udp: socket failed: ") + std::strerror(errno));
  }
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), len) != 0) {
    const int e = errno;
    ::close(fd);
    ++stats_.open_failures;
    throw std::runtime_error("udp: bind " + host_ + ":" + std::to_string(port_) +
                             " failed: " + std::strerror(e));
  }
  if (!remote_.empty()) {
    const std::size_t colon = remote_.rfind(':');
    sockaddr_storage peer{};
    socklen_t plen = 0;
    if (!resolveUdp(remote_.substr(0, colon), std::atoi(remote_.c_str() + colon + 1), &peer,
                    &plen)) {
      ::close(fd);
      throw std::runtime_error("udp: cannot resolve remote '" + remote_ + "'");
    }
    peer_.assign(reinterpret_cast<std::uint8_t*>(&peer),
                 reinterpret_cast<std::uint8_t*>(&peer) + plen);
  }
  fd_ = fd;
}

void UdpTransport::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

int UdpTransport::localPort() const {
  sockaddr_in a{};
  socklen_t len = sizeof(a);
  if (fd_ < 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    return -1;
  }
  return ntohs(a.sin_port);
}

Transport::ReadResult UdpTransport::read(std::uint8_t* buffer, std::size_t capacity,
                                         std::chrono::milliseconds timeout) {
  ReadResult r;
  if (fd_ < 0) {
    r.status = Status::kDisconnected;
    return r;
  }
  r = pollAndRead(fd_, timeout, stats_, [&] {
    sockaddr_storage from{};
    socklen_t flen = sizeof(from);
    const ssize_t n =
        ::recvfrom(fd_, buffer, capacity, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &flen);
    if (n > 0 && remote_.empty()) {
      peer_.assign(reinterpret_cast<std::uint8_t*>(&from),
                   reinterpret_cast<std::uint8_t*>(&from) + flen);
    }
    return n;
  });
  if (r.status == Status::kDisconnected) {
    // A datagram socket has no link to lose: an empty datagram or a receive error (an ICMP
    // port unreachable after a reply) is only "nothing this time".
    r.status = Status::kTimeout;
  }
  return r;
}

bool UdpTransport::write(const std::uint8_t* data, std::size_t n) {
  if (fd_ < 0 || peer_.empty()) {
    return false;
  }
  const ssize_t w = ::sendto(fd_, data, n, 0, reinterpret_cast<const sockaddr*>(peer_.data()),
                             static_cast<socklen_t>(peer_.size()));
  if (w != static_cast<ssize_t>(n)) {
    return false;
  }
  stats_.bytes_out += n;
  return true;
}

}  // namespace transport
}  // namespace endurance_driver
