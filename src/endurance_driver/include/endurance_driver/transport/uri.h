// Device address URIs: scheme://host:port/path?key=value&...
#pragma once

#include <map>
#include <string>

namespace endurance_driver {
namespace transport {

struct Uri {
  std::string scheme;  ///< serial, tcp, udp, file
  std::string host;    ///< tcp/udp host (udp: bind address)
  int port = -1;       ///< tcp/udp port, -1 when absent
  std::string path;    ///< serial device / file path
  std::map<std::string, std::string> query;

  /// Throws std::invalid_argument with a message naming the part that is wrong.
  static Uri parse(const std::string& text);

  /// Query value or `fallback`.
  std::string get(const std::string& key, const std::string& fallback) const;
  /// Query value as a number; throws std::invalid_argument naming `key` and [lo, hi].
  double getNumber(const std::string& key, double fallback, double lo, double hi) const;
};

}  // namespace transport
}  // namespace endurance_driver
