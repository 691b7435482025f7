#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "endurance_sim/config_error.h"

namespace endurance_sim {

// A node of a YAML file together with the file name and the dotted path that leads to it, so that
// every validation error can say "file: field 'a.b[2].c': expected ..., got ...".
class YamlField {
 public:
  // Loads and parses a file; throws ConfigError naming the file when it is missing or not YAML.
  static YamlField loadFile(const std::string& path);

  YamlField(std::string file, std::string path, YAML::Node node);

  // Child by key or index; the child may not exist (exists() == false); conversions then throw.
  YamlField operator[](const std::string& key) const;
  YamlField operator[](std::size_t index) const;

  bool exists() const;
  bool isSequence() const;
  bool isMap() const;
  // Number of elements of a sequence; throws unless it is a sequence of [min, max] elements.
  std::size_t sequenceSize(std::size_t min, std::size_t max, const std::string& expected) const;

  double asDouble(double min, double max, const std::string& unit) const;
  double asDouble(double min, double max, const std::string& unit, double fallback) const;
  bool asBool() const;
  bool asBool(bool fallback) const;
  std::string asString() const;
  // A sequence of exactly n numbers, each in [min, max].
  std::vector<double> asDoubles(std::size_t n, double min, double max,
                                const std::string& unit) const;
  Eigen::Vector3d asVector3(double min, double max, const std::string& unit) const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  // Throws ConfigError "file: field 'path': expected <expected>, got <what the file holds>".
  [[noreturn]] void fail(const std::string& expected) const;

 private:
  std::string describe() const;

  std::string file_;
  std::string path_;
  YAML::Node node_;
};

// Directory part of a path ("" for a bare file name) and a path resolved against a directory.
std::string directoryOf(const std::string& path);
std::string resolvePath(const std::string& base_dir, const std::string& path);

}  // namespace endurance_sim
