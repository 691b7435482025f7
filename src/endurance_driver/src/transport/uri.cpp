#include "endurance_driver/transport/uri.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace endurance_driver {
namespace transport {

Uri Uri::parse(const std::string& text) {
  Uri u;
  const std::size_t sep = text.find("://");
  if (sep == std::string::npos || sep == 0) {
    throw std::invalid_argument("device uri '" + text +
                                "': expected scheme://..., scheme one of serial, tcp, udp, file");
  }
  u.scheme = text.substr(0, sep);
  std::string rest = text.substr(sep + 3);
  const std::size_t q = rest.find('?');
  if (q != std::string::npos) {
    const std::string query = rest.substr(q + 1);
    rest = rest.substr(0, q);
    std::stringstream ss(query);
    std::string item;
    while (std::getline(ss, item, '&')) {
      if (item.empty()) {
        continue;
      }
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw std::invalid_argument("device uri '" + text + "': query item '" + item +
                                    "' is not key=value");
      }
      u.query[item.substr(0, eq)] = item.substr(eq + 1);
    }
  }
  if (u.scheme == "serial" || u.scheme == "file") {
    u.path = rest;
    if (u.path.empty() || u.path[0] != '/') {
      throw std::invalid_argument("device uri '" + text + "': " + u.scheme +
                                  " needs an absolute path (" + u.scheme + ":///dev/...)");
    }
    return u;
  }
  if (u.scheme == "tcp" || u.scheme == "udp") {
    const std::size_t slash = rest.find('/');
    if (slash != std::string::npos) {
      rest = rest.substr(0, slash);
    }
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string::npos) {
      throw std::invalid_argument("device uri '" + text + "': " + u.scheme + " needs host:port");
    }
    u.host = rest.substr(0, colon);
    const std::string port = rest.substr(colon + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || p < 0 || p > 65535) {
      throw std::invalid_argument("device uri '" + text + "': port '" + port +
                                  "' must be an integer in [0, 65535]");
    }
    u.port = static_cast<int>(p);
    if (u.host.empty()) {
      u.host = "127.0.0.1";
    }
    return u;
  }
  throw std::invalid_argument("device uri '" + text + "': unknown scheme '" + u.scheme +
                              "' (allowed: serial, tcp, udp, file)");
}

std::string Uri::get(const std::string& key, const std::string& fallback) const {
  const auto it = query.find(key);
  return it == query.end() ? fallback : it->second;
}

double Uri::getNumber(const std::string& key, double fallback, double lo, double hi) const {
  const auto it = query.find(key);
  if (it == query.end()) {
    return fallback;
  }
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || !(v >= lo && v <= hi)) {
    std::ostringstream msg;
    msg << "device uri: " << key << "='" << it->second << "' must be a number in [" << lo << ", "
        << hi << "]";
    throw std::invalid_argument(msg.str());
  }
  return v;
}

}  // namespace transport
}  // namespace endurance_driver
