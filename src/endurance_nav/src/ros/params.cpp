#include "endurance_nav/params.h"

#include <yaml-cpp/yaml.h>

#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace endurance_nav {
namespace {

using endurance_common::ParamValue;

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '/')) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

ParamValue fromYaml(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      std::map<std::string, ParamValue> members;
      for (const auto& kv : node) members[kv.first.as<std::string>()] = fromYaml(kv.second);
      return ParamValue::map(std::move(members));
    }
    case YAML::NodeType::Sequence: {
      std::vector<ParamValue> items;
      for (std::size_t i = 0; i < node.size(); ++i) items.push_back(fromYaml(node[i]));
      return ParamValue::list(std::move(items));
    }
    case YAML::NodeType::Scalar: {
      if (node.Tag() == "!") return ParamValue::text(node.Scalar());  // quoted: a string
      int i = 0;
      double d = 0.0;
      bool b = false;
      if (YAML::convert<int>::decode(node, i)) return ParamValue::integer(i);
      if (YAML::convert<double>::decode(node, d)) return ParamValue::real(d);
      if (YAML::convert<bool>::decode(node, b)) return ParamValue::boolean(b);
      return ParamValue::text(node.Scalar());
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  return ParamValue::text(std::string());
}

void merge(ParamValue* into, const ParamValue& from) {
  for (const auto& [key, value] : from.members()) {
    auto& members = into->members();
    const auto it = members.find(key);
    if (value.type() == ParamValue::Type::kMap && it != members.end() &&
        it->second.type() == ParamValue::Type::kMap) {
      merge(&it->second, value);
    } else {
      members[key] = value;
    }
  }
}

}  // namespace

ParamValue paramsFromYamlFiles(const std::vector<std::string>& files) {
  ParamValue tree = ParamValue::map({});
  for (const std::string& file : files) {
    YAML::Node root;
    try {
      root = YAML::LoadFile(file);
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(file + ": " + e.what());
    }
    if (root.IsNull()) continue;
    if (!root.IsMap()) throw std::runtime_error(file + ": expected a mapping of parameters");
    merge(&tree, fromYaml(root));
  }
  return tree;
}

void setParam(ParamValue* tree, const std::string& path, ParamValue value) {
  const std::vector<std::string> parts = splitPath(path);
  if (parts.empty()) throw std::invalid_argument("setParam: empty path");
  ParamValue* v = tree;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (v->type() != ParamValue::Type::kMap) *v = ParamValue::map({});
    ParamValue& next = v->members()[parts[i]];
    if (next.type() != ParamValue::Type::kMap) next = ParamValue::map({});
    v = &next;
  }
  if (v->type() != ParamValue::Type::kMap) *v = ParamValue::map({});
  v->members()[parts.back()] = std::move(value);
}

}  // namespace endurance_nav
