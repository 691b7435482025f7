// Internal POSIX helpers of the transports (not installed).
#pragma once

#include <poll.h>

#include <algorithm>
#include <cerrno>

#include <chrono>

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

}  // namespace transport
}  // namespace endurance_driver
