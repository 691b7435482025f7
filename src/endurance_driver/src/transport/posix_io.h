// Internal POSIX helpers of the transports (not installed).
#pragma once

#include <poll.h>
#include <sys/types.h>

#include <algorithm>
#include <cerrno>
#include <chrono>

#include "endurance_driver/transport/transport.h"

namespace endurance_driver {
namespace transport {

/// poll() for readability; returns >0 readable, 0 timeout, <0 error (EINTR retried).
inline int waitReadable(int fd, std::chrono::milliseconds timeout) {
  pollfd p{};
  p.fd = fd;
  p.events = POLLIN;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    const int r = ::poll(&p, 1, static_cast<int>(std::max<long long>(0, left.count())));
    if (r < 0 && errno == EINTR) {
      continue;
    }
    if (r > 0 && (p.revents & (POLLIN | POLLHUP | POLLERR)) == 0) {
      return 0;
    }
    return r;
  }
}

/// One bounded wait-and-read, shared by the serial, TCP and UDP transports: waits at most
/// `timeout` for `fd`, then calls `read_once()` (a read(2)-like call returning ssize_t) once.
///   kData: read_once() returned bytes; they are counted in stats.bytes_in.
///   kTimeout: nothing arrived, or the read would block or was interrupted (EAGAIN, EINTR).
///   kDisconnected: hang-up, end of stream (0 bytes) or another error. What a loss means is
///     the caller's: the serial port closes, TCP reconnects after its backoff, UDP ignores it.
template <typename ReadOnce>
Transport::ReadResult pollAndRead(int fd, std::chrono::milliseconds timeout, TransportStats& stats,
                                  ReadOnce&& read_once) {
  Transport::ReadResult r;
  const int w = waitReadable(fd, timeout);
  if (w == 0) {
    return r;
  }
  const ssize_t n = w > 0 ? read_once() : -1;
  if (n > 0) {
    r.status = Transport::Status::kData;
    r.bytes = static_cast<std::size_t>(n);
    stats.bytes_in += r.bytes;
    return r;
  }
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
    return r;
  }
  r.status = Transport::Status::kDisconnected;
  return r;
}

}  // namespace transport
}  // namespace endurance_driver
