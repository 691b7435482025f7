#include "endurance_driver/transport/transport.h"

#include <stdexcept>

namespace endurance_driver {
namespace transport {

std::unique_ptr<Transport> makeTransport(const std::string& text) {
  const Uri uri = Uri::parse(text);
  if (uri.scheme == "serial") {
    return std::make_unique<SerialTransport>(uri);
  }
  if (uri.scheme == "tcp") {
    return std::make_unique<TcpTransport>(uri);
  }
  if (uri.scheme == "udp") {
    return std::make_unique<UdpTransport>(uri);
  }
  if (uri.scheme == "file") {
    return std::make_unique<FileTransport>(uri);
  }
  throw std::invalid_argument("device uri '" + text + "': unknown scheme '" + uri.scheme +
                              "' (allowed: serial, tcp, udp, file)");
}

}  // namespace transport
}  // namespace endurance_driver
