#include "endurance_sim/emulators/socket_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace endurance_sim {
namespace emulators {

namespace {

sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

void setNonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

}  // namespace

TcpServer::TcpServer(int port) : port_(port) {}
TcpServer::~TcpServer() { close(); }

bool TcpServer::open(std::string* error) {
  if (listen_fd_ >= 0) {
    return true;
  }
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) {
    *error = std::string("socket: ") + std::strerror(errno);
    return false;
  }
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in a = loopback(port_);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 || ::listen(fd, 4) != 0) {
    *error = "tcp://127.0.0.1:" + std::to_string(port_) + ": " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  setNonBlocking(fd);
  listen_fd_ = fd;
  return true;
}

void TcpServer::close() {
  for (int c : clients_) {
    ::close(c);
  }
  clients_.clear();
  if (listen_fd_ >= 0) {
    ::close(listen_fd_);
    listen_fd_ = -1;
  }
}

void TcpServer::poll(std::vector<std::uint8_t>* received) {
  if (listen_fd_ < 0) {
    return;
  }
  for (;;) {
    const int c = ::accept(listen_fd_, nullptr, nullptr);
    if (c < 0) {
      break;
    }
    setNonBlocking(c);
    const int one = 1;
    ::setsockopt(c, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    clients_.push_back(c);
  }
  std::uint8_t buf[512];
  for (auto it = clients_.begin(); it != clients_.end();) {
    const ssize_t n = ::recv(*it, buf, sizeof(buf), 0);
    if (n > 0) {
      if (received != nullptr) {
        received->insert(received->end(), buf, buf + n);
      }
      continue;  // read again from the same client
    }
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) {
      ::close(*it);
      it = clients_.erase(it);
    } else {
      ++it;
    }
  }
}

void TcpServer::send(const std::uint8_t* data, std::size_t n) {
  for (auto it = clients_.begin(); it != clients_.end();) {
    const ssize_t w = ::send(*it, data, n, MSG_NOSIGNAL);
    if (w != static_cast<ssize_t>(n)) {
      // A client that cannot keep up or went away is dropped; it may reconnect.
      ::close(*it);
      it = clients_.erase(it);
    } else {
      bytes_sent_ += n;
      ++it;
    }
  }
}

UdpSender::UdpSender(int port) : port_(port) {}
UdpSender::~UdpSender() { close(); }

bool UdpSender::open(std::string* error) {
  if (fd_ >= 0) {
    return true;
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) {
    *error = std::string("socket: ") + std::strerror(errno);
    return false;
  }
  return true;
}

void UdpSender::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

bool UdpSender::send(const std::string& datagram) {
  if (fd_ < 0) {
    return false;
  }
  sockaddr_in a = loopback(port_);
  return ::sendto(fd_, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&a),
                  sizeof(a)) == static_cast<ssize_t>(datagram.size());
}

}  // namespace emulators
}  // namespace endurance_sim
