#include "endurance_driver/protocol/json_decoder.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "endurance_driver/protocol/copley.h"
#include "endurance_driver/protocol/mip.h"
#include "endurance_driver/protocol/pa500.h"
#include "endurance_driver/protocol/paroscientific.h"
#include "endurance_driver/protocol/pd0.h"
#include "endurance_driver/protocol/psimssb.h"
#include "endurance_driver/protocol/sonde.h"

namespace endurance_driver {
namespace protocol {

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) {
    return "null";
  }
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.15g", v);
  return buf;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u > 0x7E) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace {

// Tiny ordered object builder.
class Obj {
 public:
  Obj& num(const char* k, double v) { return raw(k, jsonNumber(v)); }
  Obj& integer(const char* k, long long v) { return raw(k, std::to_string(v)); }
  Obj& boolean(const char* k, bool v) { return raw(k, v ? "true" : "false"); }
  Obj& str(const char* k, const std::string& v) { return raw(k, jsonString(v)); }
  template <typename C>
  Obj& nums(const char* k, const C& c) {
    std::string s = "[";
    for (auto it = c.begin(); it != c.end(); ++it) {
      s += (it == c.begin() ? "" : ",") + jsonNumber(static_cast<double>(*it));
    }
    return raw(k, s + "]");
  }
  Obj& raw(const char* k, const std::string& v) {
    body_ += (body_.empty() ? "" : ",") + jsonString(k) + ":" + v;
    return *this;
  }
  std::string str() const { return "{" + body_ + "}"; }

 private:
  std::string body_;
};

class MipJson : public JsonDecoder {
 public:
  void feed(const std::uint8_t* d, std::size_t n, std::ostream& out) override {
    mip::MipParser::Output o;
    parser_.feed(d, n, o);
    emit(o, out);
  }
  void finish(std::ostream& out) override {
    mip::MipParser::Output o;
    parser_.finish(o);
    emit(o, out);
  }
  const ParserStats& stats() const override { return parser_.stats(); }

 private:
  void emit(const mip::MipParser::Output& o, std::ostream& out) {
    for (const auto& s : o.ahrs) {
      Obj j;
      j.str("type", "imu");
      if (s.has_quaternion) {
        j.raw("orientation", Obj()
                                 .num("w", s.quaternion[0])
                                 .num("x", s.quaternion[1])
                                 .num("y", s.quaternion[2])
                                 .num("z", s.quaternion[3])
                                 .str());
      }
      if (s.has_gyro) {
        j.raw("angular_velocity",
              Obj().num("x", s.gyro[0]).num("y", s.gyro[1]).num("z", s.gyro[2]).str());
      }
      if (s.has_accel) {
        j.raw("linear_acceleration",
              Obj().num("x", s.accel[0]).num("y", s.accel[1]).num("z", s.accel[2]).str());
      }
      if (s.has_internal_time) {
        j.num("internal_time", s.internal_time);
      }
      if (s.has_gps_time) {
        j.num("gps_time_of_week", s.gps_time_of_week).integer("gps_week", s.gps_week);
      }
      out << j.str() << '\n';
    }
  }
  mip::MipParser parser_;
};

class Pd0Json : public JsonDecoder {
 public:
  void feed(const std::uint8_t* d, std::size_t n, std::ostream& out) override {
    std::vector<pd0::Ensemble> ens;
    parser_.feed(d, n, ens);
    emit(ens, out);
  }
  void finish(std::ostream& out) override {
    std::vector<pd0::Ensemble> ens;
    parser_.finish(ens);
    emit(ens, out);
  }
  const ParserStats& stats() const override { return parser_.stats(); }

 private:
  void emit(const std::vector<pd0::Ensemble>& ens, std::ostream& out) {
    for (const auto& e : ens) {
      const auto& v = e.variable;
      Obj j;
      j.str("type", "dvl")
          .integer("ensemble_number", v.ensemble_number)
          .num("instrument_time", v.has_time ? v.time : NAN)
          .integer("coordinate_mode", static_cast<int>(e.fixed.frame()))
          .boolean("bottom_lock", e.bottomLock())
          .boolean("three_beam_solution", e.threeBeamSolution())
          .num("heading", v.heading)
          .num("pitch", v.pitch)
          .num("roll", v.roll)
          .num("sound_speed", v.speed_of_sound)
          .num("temperature", v.temperature)
          .num("salinity", v.salinity)
          .num("pressure", v.has_pressure ? v.pressure : NAN);
      if (e.has_bottom_track) {
        const auto& b = e.bottom_track;
        j.integer("num_good_beams", b.validBeams())
            .nums("range", b.range)
            .nums("bt_velocity", b.velocity)
            .nums("beam_correlation", b.correlation)
            .nums("beam_amplitude", b.eval_amplitude)
            .nums("beam_percent_good", b.percent_good);
      }
      if (e.has_velocity) {
        j.integer("num_cells", static_cast<long long>(e.velocity.size()))
            .num("cell_length", e.fixed.cell_length)
            .num("bin1_distance", e.fixed.bin1_distance);
      }
      out << j.str() << '\n';
    }
  }
  pd0::Pd0Parser parser_;
};

class ParoJson : public JsonDecoder {
 public:
  explicit ParoJson(paro::Unit unit) : parser_(unit) {}
  void feed(const std::uint8_t* d, std::size_t n, std::ostream& out) override {
    std::vector<paro::PressureSample> v;
    parser_.feed(d, n, v);
    for (const auto& s : v) {
      out << Obj()
                 .str("type", "fluid_pressure")
                 .num("fluid_pressure", s.pressure)
                 .integer("source_address", s.source)
                 .str("unit", paro::unitName(s.unit))
                 .num("value", s.value)
                 .str()
          << '\n';
    }
  }
  void finish(std::ostream&) override { parser_.finish(); }
  const ParserStats& stats() const override { return parser_.stats(); }

 private:
  paro::ParoParser parser_;
};

class PsimssbJson : public JsonDecoder {
 public:
  void feed(const std::uint8_t* d, std::size_t n, std::ostream& out) override {
    std::vector<psimssb::UsblFix> v;
    parser_.feed(d, n, v);
    for (const auto& f : v) {
      Obj j;
      j.str("type", "usbl_fix")
          .num("instrument_time_of_day", f.has_time ? f.utc_time_of_day : NAN)
          .str("transponder_id", f.transponder)
          .integer("status", f.status_ok ? 0 : 1)
          .str("error_code", f.error_code)
          .str("coordinate_system", std::string(1, f.coord_system))
          .str("orientation", std::string(1, f.orientation))
          .str("filter", std::string(1, f.filter))
          .num("x", f.x)
          .num("y", f.y)
          .num("depth", f.depth);
      if (f.coord_system == 'C' && f.orientation == 'H') {
        // FLU (usbl_link) only where the sentence is in the transceiver's own axes.
        double fx = 0;
        double fy = 0;
        double fz = 0;
        f.toFlu(&fx, &fy, &fz);
        j.raw("position", Obj().num("x", fx).num("y", fy).num("z", fz).str());
      }
      out << j.num("range", f.coord_system == 'C'
                                ? std::sqrt(f.x * f.x + f.y * f.y + f.depth * f.depth)
                                : NAN)
                 .num("expected_accuracy", f.expected_accuracy)
                 .str()
          << '\n';
    }
  }
  void finish(std::ostream&) override { parser_.finish(); }
  const ParserStats& stats() const override { return parser_.stats(); }

 private:
  psimssb::PsimssbParser parser_;
};

class Pa500Json : public JsonDecoder {
 public:
  Pa500Json(double lo, double hi) : parser_(lo, hi) {}
  void feed(const std::uint8_t* d, std::size_t n, std::ostream& out) override {
    std::vector<pa500::RangeSample> v;
    parser_.feed(d, n, v);
    for (const auto& s : v) {
      // sensor_msgs/Range: +inf means "no return" (REP-117).
      out << Obj()
                 .str("type", "range")
                 .raw("range", s.valid ? jsonNumber(s.range) : std::string("\"+inf\""))
                 .boolean("valid", s.valid)
                 .str()
          << '\n';
    }
  }
  void finish(std::ostream&) override { parser_.finish(); }
  const ParserStats& stats() const override { return parser_.stats(); }

 private:
  pa500::Pa500Parser parser_;
};

class SondeJson : public JsonDecoder {
 public:
  explicit SondeJson(sonde::SondeFormat f) : parser_(std::move(f)) {}
  void feed(const std::uint8_t* d, std::size_t n, std::ostream& out) override {
    std::vector<sonde::SondeSample> v;
    parser_.feed(d, n, v);
    for (const auto& s : v) {
      Obj j;
      j.str("type", "sonde_sample")
          .num("instrument_time", s.has_time ? s.time : NAN)
          .num("depth", s.depth)
          .num("conductivity", s.conductivity)
          .num("temperature", s.temperature)
          .num("pressure", s.pressure)
          .num("ph", s.ph)
          .num("orp", s.orp)
          .num("chlorophyll", s.chlorophyll)
          .num("turbidity", s.turbidity)
          .num("cdom", s.cdom)
          .num("ambient_light", s.ambient_light)
          .num("salinity", s.salinity)
          .num("specific_conductance", s.specific_conductance)
          .num("do_saturation", s.do_saturation)
          .num("do_concentration", s.do_concentration)
          .num("battery", s.battery);
      out << j.str() << '\n';
    }
  }
  void finish(std::ostream&) override { parser_.finish(); }
  const ParserStats& stats() const override { return parser_.stats(); }

 private:
  sonde::SondeParser parser_;
};

class CopleyJson : public JsonDecoder {
 public:
  void feed(const std::uint8_t* d, std::size_t n, std::ostream& out) override {
    std::vector<copley::Reply> v;
    parser_.feed(d, n, v);
    for (const auto& r : v) {
      Obj j;
      j.str("type", "copley_reply");
      switch (r.type) {
        case copley::Reply::Type::kValue:
          j.str("reply", "value").integer("value", r.value);
          break;
        case copley::Reply::Type::kOk:
          j.str("reply", "ok");
          break;
        case copley::Reply::Type::kError:
          j.str("reply", "error").integer("error_code", r.error_code);
          break;
      }
      out << j.str() << '\n';
    }
  }
  void finish(std::ostream&) override { parser_.finish(); }
  const ParserStats& stats() const override { return parser_.stats(); }

 private:
  copley::CopleyParser parser_;
};

}  // namespace

const std::vector<std::string>& protocolNames() {
  static const std::vector<std::string> names{"mip",   "pd0",   "paro",  "psimssb",
                                              "pa500", "sonde", "copley"};
  return names;
}

std::unique_ptr<JsonDecoder> makeJsonDecoder(const std::string& protocol, const DecoderOptions& o) {
  if (protocol == "mip") {
    return std::make_unique<MipJson>();
  }
  if (protocol == "pd0") {
    return std::make_unique<Pd0Json>();
  }
  if (protocol == "paro") {
    const auto unit = paro::unitFromName(o.paro_unit);
    if (!unit) {
      throw std::invalid_argument("paro_unit '" + o.paro_unit +
                                  "' unknown (allowed: psi, hPa, mbar, bar, kPa, MPa, inHg, "
                                  "mmHg, mH2O, Pa)");
    }
    return std::make_unique<ParoJson>(*unit);
  }
  if (protocol == "psimssb") {
    return std::make_unique<PsimssbJson>();
  }
  if (protocol == "pa500") {
    return std::make_unique<Pa500Json>(o.pa500_min_range, o.pa500_max_range);
  }
  if (protocol == "sonde") {
    return std::make_unique<SondeJson>(
        sonde::SondeFormat::fromSpec(o.sonde_columns, o.sonde_delimiter, o.sonde_hydrolab));
  }
  if (protocol == "copley") {
    return std::make_unique<CopleyJson>();
  }
  throw std::invalid_argument("protocol '" + protocol +
                              "' unknown (allowed: mip, pd0, paro, psimssb, pa500, sonde, copley)");
}

}  // namespace protocol
}  // namespace endurance_driver
