#include "endurance_sim/yaml_field.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "endurance_common/params.h"

namespace endurance_sim {

namespace {

std::string formatRange(double min, double max, const std::string& unit) {
  return endurance_common::Range::closed(min, max).str(unit);
}

}  // namespace

YamlField YamlField::loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw ConfigError(path + ": cannot open file (expected a readable YAML file)");
  }
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap()) {
      throw ConfigError(path + ": expected a YAML mapping at the top level");
    }
    return YamlField(path, "", root);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML (line " + std::to_string(e.mark.line + 1) +
                      "): " + e.msg);
  }
}

YamlField::YamlField(std::string file, std::string path, YAML::Node node)
    : file_(std::move(file)), path_(std::move(path)), node_(std::move(node)) {}

YamlField YamlField::operator[](const std::string& key) const {
  const std::string child_path = path_.empty() ? key : path_ + "." + key;
  if (!node_ || !node_.IsMap()) {
    return YamlField(file_, child_path, YAML::Node(YAML::NodeType::Undefined));
  }
  const YAML::Node& const_node = node_;
  return YamlField(file_, child_path, const_node[key]);
}

YamlField YamlField::operator[](std::size_t index) const {
  const std::string child_path = path_ + "[" + std::to_string(index) + "]";
  if (!node_ || !node_.IsSequence() || index >= node_.size()) {
    return YamlField(file_, child_path, YAML::Node(YAML::NodeType::Undefined));
  }
  const YAML::Node& const_node = node_;
  return YamlField(file_, child_path, const_node[index]);
}

bool YamlField::exists() const { return node_.IsDefined() && !node_.IsNull(); }
bool YamlField::isSequence() const { return node_.IsDefined() && node_.IsSequence(); }
bool YamlField::isMap() const { return node_.IsDefined() && node_.IsMap(); }

std::size_t YamlField::sequenceSize(std::size_t min, std::size_t max,
                                    const std::string& expected) const {
  if (!isSequence() || node_.size() < min || node_.size() > max) {
    fail(expected);
  }
  return node_.size();
}

std::string YamlField::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) {
    return "the field is missing";
  }
  if (node_.IsScalar()) {
    return "got '" + node_.Scalar() + "'";
  }
  if (node_.IsSequence()) {
    return "got a sequence of " + std::to_string(node_.size()) + " elements";
  }
  return "got a mapping";
}

void YamlField::fail(const std::string& expected) const {
  throw ConfigError(file_ + ": field '" + path_ + "': expected " + expected + ", " + describe());
}

double YamlField::asDouble(double min, double max, const std::string& unit) const {
  const std::string expected = "a number in " + formatRange(min, max, unit);
  if (!exists() || !node_.IsScalar()) {
    fail(expected);
  }
  double value = 0.0;
  try {
    value = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail(expected);
  }
  if (!endurance_common::Range::closed(min, max).contains(value)) {
    fail(expected);
  }
  return value;
}

double YamlField::asDouble(double min, double max, const std::string& unit, double fallback) const {
  return exists() ? asDouble(min, max, unit) : fallback;
}

bool YamlField::asBool() const {
  if (!exists() || !node_.IsScalar()) {
    fail("true or false");
  }
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("true or false");
  }
}

bool YamlField::asBool(bool fallback) const { return exists() ? asBool() : fallback; }

std::string YamlField::asString() const {
  if (!exists() || !node_.IsScalar() || node_.Scalar().empty()) {
    fail("a non-empty string");
  }
  return node_.Scalar();
}

std::vector<double> YamlField::asDoubles(std::size_t n, double min, double max,
                                         const std::string& unit) const {
  const std::string expected =
      "a sequence of " + std::to_string(n) + " numbers in " + formatRange(min, max, unit);
  if (!isSequence() || node_.size() != n) {
    fail(expected);
  }
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back((*this)[i].asDouble(min, max, unit));
  }
  return out;
}

Eigen::Vector3d YamlField::asVector3(double min, double max, const std::string& unit) const {
  const std::vector<double> v = asDoubles(3, min, max, unit);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

std::string resolvePath(const std::string& base_dir, const std::string& path) {
  if (path.empty() || path[0] == '/' || base_dir.empty()) {
    return path;
  }
  return base_dir + "/" + path;
}

}  // namespace endurance_sim
