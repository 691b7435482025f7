// A YAML document as a ParamValue tree, so that files (mission files, configs read without a
// parameter server) are read and checked by the same ParamReader as ROS parameters: typed values,
// ranges with units, errors naming the field, unknown keys listed. Header-only; link yaml-cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "endurance_common/params.h"

namespace endurance_common {

/// Scalars become bool (true/false, as YAML 1.2 spells them), integer, real or string, in that
/// order of preference; sequences lists; maps maps. Throws ParamError for a map key that is not
/// a scalar.
inline ParamValue fromYaml(const YAML::Node& node, const std::string& where = "") {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      if (node.Tag() != "!") {  // a quoted scalar stays a string
        if (s == "true" || s == "True" || s == "TRUE") return ParamValue::boolean(true);
        if (s == "false" || s == "False" || s == "FALSE") return ParamValue::boolean(false);
        std::int64_t i = 0;
        if (YAML::convert<std::int64_t>::decode(node, i) &&
            s.find_first_of(".eE") == std::string::npos) {
          return ParamValue::integer(i);
        }
        double d = 0.0;
        if (YAML::convert<double>::decode(node, d)) return ParamValue::real(d);
      }
      return ParamValue::text(s);
    }
    case YAML::NodeType::Sequence: {
      std::vector<ParamValue> items;
      for (std::size_t i = 0; i < node.size(); ++i) {
        items.push_back(fromYaml(node[i], where + "[" + std::to_string(i) + "]"));
      }
      return ParamValue::list(std::move(items));
    }
    case YAML::NodeType::Map: {
      std::map<std::string, ParamValue> members;
      for (const auto& kv : node) {
        if (!kv.first.IsScalar()) throw ParamError(where, where + ": a map key must be a scalar");
        const std::string key = kv.first.Scalar();
        members[key] = fromYaml(kv.second, where.empty() ? key : where + "/" + key);
      }
      return ParamValue::map(std::move(members));
    }
    default:
      return ParamValue();
  }
}

/// Parses a YAML file into a tree; a file that cannot be read or parsed throws ParamError naming
/// the file (and yaml-cpp's line and column).
inline ParamValue loadYamlFile(const std::string& path) {
  try {
    return fromYaml(YAML::LoadFile(path));
  } catch (const YAML::BadFile&) {
    throw ParamError(path, path + ": cannot be read");
  } catch (const YAML::Exception& e) {
    throw ParamError(path, path + ": not valid YAML: " + e.what());
  }
}

}  // namespace endurance_common
