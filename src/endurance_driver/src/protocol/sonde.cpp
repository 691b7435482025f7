#include "endurance_driver/protocol/sonde.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "endurance_driver/protocol/ascii_util.h"

namespace endurance_driver {
namespace protocol {
namespace sonde {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct UnitDef {
  const char* unit;
  double scale;
  double offset;
};
struct QuantityDef {
  const char* name;
  Quantity quantity;
  std::vector<UnitDef> units;  // first = default
};

const std::vector<QuantityDef>& definitions() {
  static const std::vector<QuantityDef> defs = {
      {"skip", Quantity::kSkip, {{"", 1, 0}}},
      {"date", Quantity::kDate, {{"mmddyy", 1, 0}, {"yyyy-mm-dd", 1, 0}}},
      {"time", Quantity::kTime, {{"hhmmss", 1, 0}, {"hh:mm:ss", 1, 0}}},
      {"unix_time", Quantity::kUnixTime, {{"s", 1, 0}}},
      {"conductivity",
       Quantity::kConductivity,
       {{"S/m", 1, 0}, {"mS/cm", 0.1, 0}, {"uS/cm", 1e-4, 0}}},
      {"specific_conductance",
       Quantity::kSpecificConductance,
       {{"S/m", 1, 0}, {"mS/cm", 0.1, 0}, {"uS/cm", 1e-4, 0}}},
      {"temperature",
       Quantity::kTemperature,
       {{"degC", 1, 0}, {"degF", 5.0 / 9.0, -32.0 * 5.0 / 9.0}, {"K", 1, -273.15}}},
      {"pressure",
       Quantity::kPressure,
       {{"Pa", 1, 0}, {"kPa", 1e3, 0}, {"dbar", 1e4, 0}, {"psi", 6894.757293168, 0}}},
      {"ph", Quantity::kPh, {{"pH", 1, 0}}},
      {"orp", Quantity::kOrp, {{"mV", 1e-3, 0}, {"V", 1, 0}}},
      {"chlorophyll", Quantity::kChlorophyll, {{"ug/L", 1, 0}}},
      {"turbidity", Quantity::kTurbidity, {{"NTU", 1, 0}}},
      {"cdom", Quantity::kCdom, {{"ppb", 1, 0}}},
      {"ambient_light", Quantity::kAmbientLight, {{"umol/m2/s", 1, 0}}},
      {"depth", Quantity::kDepth, {{"m", 1, 0}, {"ft", 0.3048, 0}}},
      {"salinity", Quantity::kSalinity, {{"psu", 1, 0}, {"ppt", 1, 0}}},
      {"do_saturation", Quantity::kDoSaturation, {{"percent", 1, 0}}},
      {"do_concentration", Quantity::kDoConcentration, {{"mg/L", 1, 0}}},
      {"battery", Quantity::kBattery, {{"V", 1, 0}}},
  };
  return defs;
}

bool isMissing(std::string_view f) {
  return f.empty() || f == "N/A" || f == "nan" || f == "NaN" || f == "---";
}

// Hydrolab prints MMDDYY and HHMMSS without leading zeros ("42005" = 04/20/05, "0" = 00:00:00).
std::optional<std::string> pad6(std::string_view s) {
  if (s.empty() || s.size() > 6) {
    return std::nullopt;
  }
  for (char c : s) {
    if (c < '0' || c > '9') {
      return std::nullopt;
    }
  }
  return std::string(6 - s.size(), '0') + std::string(s);
}

std::optional<double> parseDate(std::string_view s, const std::string& unit) {
  int y = 0;
  int m = 0;
  int d = 0;
  if (unit == "mmddyy") {
    const auto p = pad6(s);
    if (!p) {
      return std::nullopt;
    }
    m = std::stoi(p->substr(0, 2));
    d = std::stoi(p->substr(2, 2));
    y = std::stoi(p->substr(4, 2));
    y += y >= 70 ? 1900 : 2000;
  } else {
    if (s.size() != 10 || s[4] != '-' || s[7] != '-') {
      return std::nullopt;
    }
    const auto yy = parseUnsigned(s.substr(0, 4), 10);
    const auto mm = parseUnsigned(s.substr(5, 2), 10);
    const auto dd = parseUnsigned(s.substr(8, 2), 10);
    if (!yy || !mm || !dd) {
      return std::nullopt;
    }
    y = static_cast<int>(*yy);
    m = static_cast<int>(*mm);
    d = static_cast<int>(*dd);
  }
  if (m < 1 || m > 12 || d < 1 || d > 31) {
    return std::nullopt;
  }
  return unixTime(y, m, d, 0, 0, 0.0);
}

std::optional<double> parseTimeOfDay(std::string_view s, const std::string& unit) {
  double h = 0;
  double mi = 0;
  double sec = 0;
  if (unit == "hhmmss") {
    const auto p = pad6(s);
    if (!p) {
      return std::nullopt;
    }
    h = std::stoi(p->substr(0, 2));
    mi = std::stoi(p->substr(2, 2));
    sec = std::stoi(p->substr(4, 2));
  } else {
    if (s.size() < 8 || s[2] != ':' || s[5] != ':') {
      return std::nullopt;
    }
    const auto hh = parseUnsigned(s.substr(0, 2), 10);
    const auto mm = parseUnsigned(s.substr(3, 2), 10);
    const auto ss = parseDouble(s.substr(6));
    if (!hh || !mm || !ss || s[6] == '-') {
      return std::nullopt;
    }
    h = static_cast<double>(*hh);
    mi = static_cast<double>(*mm);
    sec = *ss;
  }
  if (h > 23 || mi > 59 || sec < 0 || sec >= 61) {
    return std::nullopt;
  }
  return h * 3600 + mi * 60 + sec;
}

}  // namespace

SondeSample::SondeSample()
    : conductivity(kNaN),
      specific_conductance(kNaN),
      temperature(kNaN),
      pressure(kNaN),
      ph(kNaN),
      orp(kNaN),
      chlorophyll(kNaN),
      turbidity(kNaN),
      cdom(kNaN),
      ambient_light(kNaN),
      depth(kNaN),
      salinity(kNaN),
      do_saturation(kNaN),
      do_concentration(kNaN),
      battery(kNaN) {}

double* SondeSample::field(Quantity q) {
  switch (q) {
    case Quantity::kConductivity:
      return &conductivity;
    case Quantity::kSpecificConductance:
      return &specific_conductance;
    case Quantity::kTemperature:
      return &temperature;
    case Quantity::kPressure:
      return &pressure;
    case Quantity::kPh:
      return &ph;
    case Quantity::kOrp:
      return &orp;
    case Quantity::kChlorophyll:
      return &chlorophyll;
    case Quantity::kTurbidity:
      return &turbidity;
    case Quantity::kCdom:
      return &cdom;
    case Quantity::kAmbientLight:
      return &ambient_light;
    case Quantity::kDepth:
      return &depth;
    case Quantity::kSalinity:
      return &salinity;
    case Quantity::kDoSaturation:
      return &do_saturation;
    case Quantity::kDoConcentration:
      return &do_concentration;
    case Quantity::kBattery:
      return &battery;
    default:
      return nullptr;
  }
}

const double* SondeSample::field(Quantity q) const {
  return const_cast<SondeSample*>(this)->field(q);
}

SondeFormat SondeFormat::fromSpec(std::string_view spec, char delimiter, bool hydrolab_dialect) {
  SondeFormat fmt;
  fmt.delimiter = delimiter;
  fmt.hydrolab_dialect = hydrolab_dialect;
  for (std::string_view token : splitFields(spec, ',')) {
    token = trim(token);
    const std::size_t colon = token.find(':');
    const std::string_view name = colon == std::string_view::npos ? token : token.substr(0, colon);
    const std::string_view unit =
        colon == std::string_view::npos ? std::string_view() : token.substr(colon + 1);
    const QuantityDef* def = nullptr;
    for (const auto& d : definitions()) {
      if (name == d.name) {
        def = &d;
      }
    }
    if (def == nullptr) {
      std::string names;
      for (const auto& d : definitions()) {
        names += std::string(names.empty() ? "" : ", ") + d.name;
      }
      throw std::invalid_argument("sonde column spec: unknown column '" + std::string(name) +
                                  "' (allowed: " + names + ")");
    }
    const UnitDef* u = unit.empty() ? &def->units.front() : nullptr;
    for (const auto& cand : def->units) {
      if (!unit.empty() && unit == cand.unit) {
        u = &cand;
      }
    }
    if (u == nullptr) {
      std::string units;
      for (const auto& cand : def->units) {
        units += std::string(units.empty() ? "" : ", ") + cand.unit;
      }
      throw std::invalid_argument("sonde column spec: unit '" + std::string(unit) +
                                  "' not allowed for column '" + std::string(name) +
                                  "' (allowed: " + units + ")");
    }
    fmt.columns.push_back(Column{def->quantity, def->name, u->unit, u->scale, u->offset});
  }
  if (fmt.columns.empty()) {
    throw std::invalid_argument("sonde column spec: no column given");
  }
  return fmt;
}

std::string SondeFormat::spec() const {
  std::string out;
  for (const Column& c : columns) {
    out += (out.empty() ? "" : ",") + c.name + (c.unit.empty() ? "" : ":" + c.unit);
  }
  return out;
}

SondeParser::SondeParser(SondeFormat format) : format_(std::move(format)) {}

std::optional<SondeSample> SondeParser::parseLine(std::string_view line, bool* date_line) {
  *date_line = false;
  if (!isPrintableAscii(line)) {
    return std::nullopt;
  }
  line = trim(line);
  if (format_.hydrolab_dialect) {
    static constexpr std::string_view kDatePrefix = "Date (MMDDYY) :";
    if (line.substr(0, kDatePrefix.size()) == kDatePrefix) {
      const auto d = parseDate(trim(line.substr(kDatePrefix.size())), "mmddyy");
      if (d) {
        has_date_ = true;
        date_ = *d;
        *date_line = true;
      }
      return std::nullopt;
    }
    if (!line.empty() && line.back() == '&') {
      line.remove_suffix(1);
      line = trim(line);
    }
  }
  const auto fields =
      format_.delimiter == ' ' ? splitWhitespace(line) : splitFields(line, format_.delimiter);
  if (fields.size() != format_.columns.size()) {
    return std::nullopt;
  }
  SondeSample s;
  std::optional<double> date;
  std::optional<double> tod;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Column& c = format_.columns[i];
    const std::string_view f = trim(fields[i]);
    switch (c.quantity) {
      case Quantity::kSkip:
        break;
      case Quantity::kDate:
        date = parseDate(f, c.unit);
        if (!date) {
          return std::nullopt;
        }
        break;
      case Quantity::kTime:
        tod = parseTimeOfDay(f, c.unit);
        if (!tod) {
          return std::nullopt;
        }
        break;
      case Quantity::kUnixTime: {
        const auto t = parseDouble(f);
        if (!t) {
          return std::nullopt;
        }
        s.has_time = true;
        s.time = *t;
        break;
      }
      default: {
        if (isMissing(f)) {
          break;  // stays NaN
        }
        const auto v = parseDouble(f);
        if (!v) {
          return std::nullopt;
        }
        *s.field(c.quantity) = *v * c.scale + c.offset;
      }
    }
  }
  if (tod) {
    if (date) {
      s.has_time = true;
      s.time = *date + *tod;
    } else if (has_date_) {
      s.has_time = true;
      s.time = date_ + *tod;
    }
  }
  return s;
}

void SondeParser::feed(const std::uint8_t* data, std::size_t n, std::vector<SondeSample>& out) {
  framer_.feed(data, n, stats_, [this, &out](std::string_view line) {
    bool date_line = false;
    auto s = parseLine(line, &date_line);
    if (date_line) {
      return;
    }
    if (!s) {
      // Printable noise glued in front of a record (e.g. a corrupted line feed): a record
      // starts with a number, date or time, so drop the leading characters that cannot.
      std::size_t k = 0;
      while (k < line.size() &&
             std::string_view("0123456789+-.").find(line[k]) == std::string_view::npos) {
        ++k;
      }
      if (k > 0 && k < line.size()) {
        s = parseLine(line.substr(k), &date_line);
        if (s) {
          ++stats_.resyncs;
          stats_.bytes_discarded += k;
        }
      }
    }
    if (!s) {
      ++stats_.malformed;
      stats_.bytes_discarded += line.size();
      return;
    }
    ++stats_.frames_ok;
    out.push_back(*s);
  });
}

std::string encode(const SondeSample& s, const SondeFormat& fmt) {
  std::string out;
  const std::string sep = fmt.delimiter == ' ' ? std::string("\t") : std::string(1, fmt.delimiter);
  const double t = s.has_time ? s.time : 0.0;
  const auto days = static_cast<std::int64_t>(std::floor(t / 86400.0));
  const double sod = t - static_cast<double>(days) * 86400.0;
  int y = 1970;
  int mo = 1;
  int d = 1;
  civilFromDays(days, &y, &mo, &d);
  char buf[64];
  for (std::size_t i = 0; i < fmt.columns.size(); ++i) {
    const Column& c = fmt.columns[i];
    if (i > 0) {
      out += sep;
    }
    switch (c.quantity) {
      case Quantity::kSkip:
        out += "0";
        break;
      case Quantity::kDate:
        if (c.unit == "mmddyy") {
          std::snprintf(buf, sizeof(buf), "%02d%02d%02d", mo, d, y % 100);
        } else {
          std::snprintf(buf, sizeof(buf), "%04d-%02d-%02d", y, mo, d);
        }
        out += buf;
        break;
      case Quantity::kTime: {
        const int whole = static_cast<int>(sod);
        if (c.unit == "hhmmss") {
          std::snprintf(buf, sizeof(buf), "%02d%02d%02d", whole / 3600, (whole / 60) % 60,
                        whole % 60);
        } else {
          std::snprintf(buf, sizeof(buf), "%02d:%02d:%06.3f", whole / 3600, (whole / 60) % 60,
                        sod - 60.0 * (whole / 60));
        }
        out += buf;
        break;
      }
      case Quantity::kUnixTime:
        std::snprintf(buf, sizeof(buf), "%.3f", t);
        out += buf;
        break;
      default: {
        const double v = *s.field(c.quantity);
        if (!std::isfinite(v)) {
          out += "N/A";
        } else {
          std::snprintf(buf, sizeof(buf), "%.7g", (v - c.offset) / c.scale);
          out += buf;
        }
      }
    }
  }
  return out + "\r\n";
}

}  // namespace sonde
}  // namespace protocol
}  // namespace endurance_driver
