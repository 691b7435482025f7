#pragma once

#include <stdexcept>
#include <string>

namespace endurance_sim {

// Thrown when a world, vehicle or simulator file is missing or malformed. The message names the
// file, the field and the expected form, so that the node can print it as its fatal error.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace endurance_sim
