#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "endurance_driver/transport/transport.h"
#include "posix_io.h"

namespace endurance_driver {
namespace transport {

namespace {

speed_t baudConstant(int baud) {
  switch (baud) {
    case 1200:
      return B1200;
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      return B0;
  }
}

}  // namespace

SerialTransport::SerialTransport(const Uri& uri)
    : Transport("serial://" + uri.path), path_(uri.path) {
  baud_ = static_cast<int>(uri.getNumber("baud", 115200, 1200, 921600));
  if (baudConstant(baud_) == B0) {
    throw std::invalid_argument(
        "serial uri: baud=" + std::to_string(baud_) +
        " not supported (allowed: 1200 2400 4800 9600 19200 38400 57600 115200 230400 460800 "
        "921600)");
  }
  parity_ = uri.get("parity", "none");
  if (parity_ != "none" && parity_ != "even" && parity_ != "odd") {
    throw std::invalid_argument("serial uri: parity='" + parity_ + "' (allowed: none, even, odd)");
  }
  flow_ = uri.get("flow", "none");
  if (flow_ != "none" && flow_ != "hardware" && flow_ != "software") {
    throw std::invalid_argument("serial uri: flow='" + flow_ +
                                "' (allowed: none, hardware, software)");
  }
  stop_bits_ = static_cast<int>(uri.getNumber("stop", 1, 1, 2));
}

SerialTransport::~SerialTransport() { close(); }

void SerialTransport::open() {
  close();
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    ++stats_.open_failures;
    throw std::runtime_error("serial " + path_ + ": open failed: " + std::strerror(errno));
  }
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    const int e = errno;
    ::close(fd);
    ++stats_.open_failures;
    throw std::runtime_error("serial " + path_ + ": not a terminal: " + std::strerror(e));
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~(PARENB | PARODD | CSTOPB | CRTSCTS);
  if (parity_ == "even") {
    t.c_cflag |= PARENB;
  } else if (parity_ == "odd") {
    t.c_cflag |= PARENB | PARODD;
  }
  if (stop_bits_ == 2) {
    t.c_cflag |= CSTOPB;
  }
  t.c_iflag &= ~(IXON | IXOFF | IXANY);
  if (flow_ == "hardware") {
    t.c_cflag |= CRTSCTS;
  } else if (flow_ == "software") {
    t.c_iflag |= IXON | IXOFF;
  }
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, baudConstant(baud_));
  ::cfsetospeed(&t, baudConstant(baud_));
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    const int e = errno;
    ::close(fd);
    ++stats_.open_failures;
    throw std::runtime_error("serial " + path_ + ": tcsetattr failed: " + std::strerror(e));
  }
  fd_ = fd;
  if (ever_opened_) {
    ++stats_.reconnects;
  }
  ever_opened_ = true;
}

void SerialTransport::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

Transport::ReadResult SerialTransport::read(std::uint8_t* buffer, std::size_t capacity,
                                            std::chrono::milliseconds timeout) {
  ReadResult r;
  if (fd_ < 0) {
    r.status = Status::kDisconnected;
    return r;
  }
  r = pollAndRead(fd_, timeout, stats_, [&] { return ::read(fd_, buffer, capacity); });
  if (r.status == Status::kDisconnected) {
    // EIO / hang-up: the device went away (USB adapter unplugged, pty closed).
    ++stats_.disconnects;
    close();
  }
  return r;
}

bool SerialTransport::write(const std::uint8_t* data, std::size_t n) {
  std::size_t done = 0;
  while (fd_ >= 0 && done < n) {
    const ssize_t w = ::write(fd_, data + done, n - done);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
    } else if (w < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 100);
    } else {
      return false;
    }
  }
  stats_.bytes_out += done;
  return done == n;
}

}  // namespace transport
}  // namespace endurance_driver
