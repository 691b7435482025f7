// One reader for every parameter of the stack: a value is read with its unit and its allowed
// range, an error names the field and the range, and the keys of a parameter tree that nobody
// read are listed (a typo in a YAML file must not silently become the default).
//
// ROS-free: the tree comes from the ROS parameter server (endurance_common/ros_params.h), from a
// YAML file, or is built by hand in a test. Cores validate their own configs with checkRange();
// nodelets read their parameters with ParamReader.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace endurance_common {

/// An invalid, mistyped or missing parameter. what() names the field and what is allowed.
class ParamError : public std::invalid_argument {
 public:
  ParamError(std::string field, const std::string& message)
      : std::invalid_argument(message), field_(std::move(field)) {}
  /// The field as written in the error, e.g. "~usbl/gate_chi2" or "points[2].depth".
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Allowed interval of a number. Bounds are inclusive unless marked open; NaN is never allowed.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi]: e.g. a speed that must be positive.
  static Range aboveTo(double lo, double hi) { return {lo, hi, true, false}; }
  static Range atLeast(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, false};
  }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range any() { return {}; }

  /// Finite and inside: an unbounded side still refuses infinity (no parameter is infinite).
  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    return hi_open ? v < hi : v <= hi;
  }

  /// "[0.1, 10]", "(0, 2]", ">= 0", "> 0".
  std::string str(const std::string& unit = "") const {
    std::ostringstream os;
    const std::string u = unit.empty() ? "" : " " + unit;
    if (std::isinf(hi) && !std::isinf(lo)) {
      os << (lo_open ? "> " : ">= ") << lo << u;
    } else if (std::isinf(lo) && !std::isinf(hi)) {
      os << (hi_open ? "< " : "<= ") << hi << u;
    } else if (std::isinf(lo) && std::isinf(hi)) {
      os << "a finite number" << u;
    } else {
      os << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]") << u;
    }
    return os.str();
  }
};

/// A number as messages write it: `digits` significant digits, no trailing zeros ("4.5", "1e+05").
inline std::string formatNumber(double v, int digits = 4) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

/// Throws ParamError unless `value` lies in `range`: "<field> = <value> <unit> outside <range>".
/// For the validate() of ROS-free configs.
inline double checkRange(const std::string& field, double value, const Range& range,
                         const std::string& unit = "") {
  if (!range.contains(value)) {
    std::ostringstream os;
    os << field << " = " << value << (unit.empty() ? "" : " " + unit) << " outside "
       << range.str(unit);
    throw ParamError(field, os.str());
  }
  return value;
}

/// The same for a closed interval [lo, hi].
inline double checkRange(const std::string& field, double value, double lo, double hi,
                         const std::string& unit = "") {
  return checkRange(field, value, Range::closed(lo, hi), unit);
}

/// One number of a config with its field name and allowed interval, for firstViolation().
struct FieldCheck {
  FieldCheck(std::string f, double v, double lo, double hi, std::string u = "")
      : field(std::move(f)), value(v), range(Range::closed(lo, hi)), unit(std::move(u)) {}
  FieldCheck(std::string f, double v, const Range& r, std::string u = "")
      : field(std::move(f)), value(v), range(r), unit(std::move(u)) {}
  std::string field;
  double value;
  Range range;
  std::string unit;
};

/// The message of the first check that fails, "<prefix><field> = <value> outside <range>", or ""
/// when all pass. For validate()s that report an error as a string rather than throw.
inline std::string firstViolation(const std::vector<FieldCheck>& checks,
                                  const std::string& prefix = "") {
  for (const FieldCheck& c : checks) {
    try {
      checkRange(prefix + c.field, c.value, c.range, c.unit);
    } catch (const ParamError& e) {
      return e.what();
    }
  }
  return "";
}

/// A tree of parameter values as the ROS parameter server or a YAML file holds them.
class ParamValue {
 public:
  enum class Type { kNone, kBool, kInt, kDouble, kString, kList, kMap };

  ParamValue() = default;
  static ParamValue boolean(bool v) {
    ParamValue p(Type::kBool);
    p.b_ = v;
    return p;
  }
  static ParamValue integer(std::int64_t v) {
    ParamValue p(Type::kInt);
    p.i_ = v;
    return p;
  }
  static ParamValue real(double v) {
    ParamValue p(Type::kDouble);
    p.d_ = v;
    return p;
  }
  static ParamValue text(std::string v) {
    ParamValue p(Type::kString);
    p.s_ = std::move(v);
    return p;
  }
  static ParamValue list(std::vector<ParamValue> v) {
    ParamValue p(Type::kList);
    p.list_ = std::move(v);
    return p;
  }
  static ParamValue map(std::map<std::string, ParamValue> v) {
    ParamValue p(Type::kMap);
    p.map_ = std::move(v);
    return p;
  }

  Type type() const { return type_; }
  bool isNumber() const { return type_ == Type::kInt || type_ == Type::kDouble; }
  bool asBool() const { return b_; }
  std::int64_t asInt() const { return i_; }
  double asDouble() const { return type_ == Type::kInt ? static_cast<double>(i_) : d_; }
  const std::string& asString() const { return s_; }
  const std::vector<ParamValue>& items() const { return list_; }
  const std::map<std::string, ParamValue>& members() const { return map_; }
  std::map<std::string, ParamValue>& members() { return map_; }

  /// The value at a '/'-separated path below this map, or nullptr.
  const ParamValue* find(const std::string& path) const {
    const ParamValue* node = this;
    std::size_t start = 0;
    while (start <= path.size()) {
      const std::size_t slash = path.find('/', start);
      const std::string part =
          path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
      if (node->type_ != Type::kMap) return nullptr;
      const auto it = node->map_.find(part);
      if (it == node->map_.end()) return nullptr;
      node = &it->second;
      if (slash == std::string::npos) return node;
      start = slash + 1;
    }
    return nullptr;
  }

  /// Every leaf path below this map ("a/b"); a list or an empty map counts as a leaf.
  void leafPaths(const std::string& prefix, std::vector<std::string>* out) const {
    for (const auto& kv : map_) {
      const std::string path = prefix.empty() ? kv.first : prefix + "/" + kv.first;
      if (kv.second.type_ == Type::kMap && !kv.second.map_.empty()) {
        kv.second.leafPaths(path, out);
      } else {
        out->push_back(path);
      }
    }
  }

  /// Human-readable name of the type, for errors.
  static const char* typeName(Type t) {
    switch (t) {
      case Type::kNone:
        return "nothing";
      case Type::kBool:
        return "true/false";
      case Type::kInt:
        return "an integer";
      case Type::kDouble:
        return "a number";
      case Type::kString:
        return "a string";
      case Type::kList:
        return "a list";
      case Type::kMap:
        return "a map";
    }
    return "?";
  }

 private:
  explicit ParamValue(Type t) : type_(t) {}
  Type type_ = Type::kNone;
  bool b_ = false;
  std::int64_t i_ = 0;
  double d_ = 0.0;
  std::string s_;
  std::vector<ParamValue> list_;
  std::map<std::string, ParamValue> map_;
};

/// Reads typed, range-checked values from a parameter tree and remembers which keys were read.
/// Every error names the field as `<prefix><path>` (prefix "~" for a node's private namespace).
class ParamReader {
 public:
  explicit ParamReader(ParamValue tree, std::string prefix = "~")
      : tree_(std::move(tree)), prefix_(std::move(prefix)) {}

  const ParamValue& tree() const { return tree_; }
  const std::string& prefix() const { return prefix_; }
  /// The field's name as errors write it.
  std::string field(const std::string& path) const { return prefix_ + path; }

  bool has(const std::string& path) const { return tree_.find(path) != nullptr; }

  /// The value at `path` (nullptr when absent), marked as read with everything below it. For
  /// structures the typed readers do not cover (lists of polygons, maps of frames).
  const ParamValue* raw(const std::string& path) {
    read_.insert(path);
    return tree_.find(path);
  }
  /// Marks keys read by someone else (e.g. dynamic_reconfigure's own parameters).
  void markRead(const std::string& path) { read_.insert(path); }

  /// A number in `range` [unit]; `fallback` when absent (the fallback is checked too).
  double number(const std::string& path, double fallback, const Range& range,
                const std::string& unit = "") {
    const ParamValue* v = raw(path);
    double x = fallback;
    if (v) {
      if (!v->isNumber()) throw typeError(path, *v, "a number");
      x = v->asDouble();
    }
    return checkRange(field(path), x, range, unit);
  }
  double number(const std::string& path, double fallback, double lo, double hi,
                const std::string& unit = "") {
    return number(path, fallback, Range::closed(lo, hi), unit);
  }
  /// A number that must be given.
  double requiredNumber(const std::string& path, const Range& range, const std::string& unit = "") {
    if (!has(path)) throw missing(path, "a number, " + range.str(unit));
    return number(path, 0.0, range, unit);
  }

  /// An integer in [lo, hi]; a real number is refused (a count is never 2.5).
  long integer(const std::string& path, long fallback, long lo, long hi) {
    const ParamValue* v = raw(path);
    long x = fallback;
    if (v) {
      if (v->type() != ParamValue::Type::kInt) throw typeError(path, *v, "an integer");
      x = static_cast<long>(v->asInt());
    }
    if (x < lo || x > hi) {
      std::ostringstream os;
      os << field(path) << " = " << x << " outside [" << lo << ", " << hi << "]";
      throw ParamError(field(path), os.str());
    }
    return x;
  }

  bool flag(const std::string& path, bool fallback) {
    const ParamValue* v = raw(path);
    if (!v) return fallback;
    if (v->type() != ParamValue::Type::kBool) throw typeError(path, *v, "true or false");
    return v->asBool();
  }

  std::string text(const std::string& path, const std::string& fallback) {
    const ParamValue* v = raw(path);
    if (!v) return fallback;
    if (v->type() != ParamValue::Type::kString) throw typeError(path, *v, "a string");
    return v->asString();
  }
  std::string requiredText(const std::string& path, const std::string& what = "a string") {
    if (!has(path)) throw missing(path, what);
    return text(path, "");
  }
  /// One of `allowed`.
  std::string choice(const std::string& path, const std::string& fallback,
                     const std::vector<std::string>& allowed) {
    const std::string s = text(path, fallback);
    for (const std::string& a : allowed) {
      if (s == a) return s;
    }
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw ParamError(field(path), field(path) + " = '" + s + "' is not one of: " + list);
  }
  /// A tf frame id: non-empty, no leading '/' (REP-105 names are relative).
  std::string frame(const std::string& path, const std::string& fallback) {
    const std::string s = text(path, fallback);
    if (s.empty() || s.front() == '/') {
      throw ParamError(field(path), field(path) + " = '" + s +
                                        "' must be a non-empty frame id without a leading '/'");
    }
    return s;
  }

  /// A list of numbers, each in `range`; `size` 0 allows any length.
  std::vector<double> numbers(const std::string& path, const std::vector<double>& fallback,
                              std::size_t size, const Range& range, const std::string& unit = "") {
    const ParamValue* v = raw(path);
    std::vector<double> out = fallback;
    if (v) {
      if (v->type() != ParamValue::Type::kList) throw typeError(path, *v, "a list of numbers");
      out.clear();
      for (std::size_t i = 0; i < v->items().size(); ++i) {
        const ParamValue& e = v->items()[i];
        if (!e.isNumber()) {
          throw ParamError(field(path), field(path) + "[" + std::to_string(i) +
                                            "] must be a number, got " +
                                            ParamValue::typeName(e.type()));
        }
        out.push_back(e.asDouble());
      }
    }
    if (size != 0 && out.size() != size) {
      throw ParamError(field(path), field(path) + " must list " + std::to_string(size) +
                                        " numbers, got " + std::to_string(out.size()));
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
      checkRange(field(path) + "[" + std::to_string(i) + "]", out[i], range, unit);
    }
    return out;
  }

  /// Leaf keys of the tree that no reader asked for (a read map covers its subtree).
  std::vector<std::string> unread() const {
    std::vector<std::string> leaves, out;
    tree_.leafPaths("", &leaves);
    for (const std::string& leaf : leaves) {
      bool covered = false;
      for (const std::string& r : read_) {
        if (leaf == r || (leaf.size() > r.size() && leaf.compare(0, r.size(), r) == 0 &&
                          leaf[r.size()] == '/')) {
          covered = true;
          break;
        }
      }
      if (!covered) out.push_back(leaf);
    }
    return out;
  }

  /// One line naming every unread key (empty when none), for a warning.
  std::string unreadMessage() const {
    const std::vector<std::string> keys = unread();
    if (keys.empty()) return "";
    std::string s =
        "unknown parameter" + std::string(keys.size() > 1 ? "s" : "") + " (never read, a typo?):";
    for (const std::string& k : keys) s += " " + field(k);
    return s;
  }

 private:
  ParamError typeError(const std::string& path, const ParamValue& v,
                       const std::string& want) const {
    return ParamError(field(path),
                      field(path) + " must be " + want + ", got " + ParamValue::typeName(v.type()));
  }
  ParamError missing(const std::string& path, const std::string& want) const {
    return ParamError(field(path), field(path) + " is required (" + want + ")");
  }

  ParamValue tree_;
  std::string prefix_;
  std::set<std::string> read_;
};

}  // namespace endurance_common
