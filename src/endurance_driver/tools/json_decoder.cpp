#include "json_decoder.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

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

// One message: nlohmann's ordered_json keeps the keys in the order they are set.
using Json = nlohmann::ordered_json;

// nlohmann's dump() writes floats as their shortest round trip ("1500.0",
// "0.017453292519943295" where %.15g gives "1500", "0.0174532925199433") and a few control
// characters as short escapes ("\t" for \u0009). The tool's lines keep the text they have
// always had, so floats and strings are written by jsonNumber / jsonString and every other
// value (null, booleans, integers) by nlohmann.
void write(const Json& j, std::string& out) {
  switch (j.type()) {
    case Json::value_t::object:
      out += '{';
      for (auto it = j.begin(); it != j.end(); ++it) {
        out += it == j.begin() ? "" : ",";
        out += jsonString(it.key());
        out += ':';
        write(it.value(), out);
      }
      out += '}';
      break;
    case Json::value_t::array:
      out += '[';
      for (auto it = j.begin(); it != j.end(); ++it) {
        out += it == j.begin() ? "" : ",";
        write(*it, out);
      }
      out += ']';
      break;
    case Json::value_t::number_float:
      out += jsonNumber(j.get<double>());
      break;
    case Json::value_t::string:
      out += jsonString(j.get_ref<const std::string&>());
      break;
    default:
      out += j.dump();
      break;
  }
}

void writeLine(const Json& j, std::ostream& out) {
  std::string text;
  write(j, text);
  out << text << '\n';
}

// A 3-vector as {"x":..,"y":..,"z":..}.
Json xyz(double x, double y, double z) { return Json{{"x", x}, {"y", y}, {"z", z}}; }

// One JSON object per decoded message, named as in the message the driver publishes.
Json toJson(const mip::AhrsSample& s) {
  Json j;
  j["type"] = "imu";
  if (s.has_quaternion) {
    const auto& q = s.quaternion;
    j["orientation"] = Json{{"w", q[0]}, {"x", q[1]}, {"y", q[2]}, {"z", q[3]}};
  }
  if (s.has_gyro) {
    j["angular_velocity"] = xyz(s.gyro[0], s.gyro[1], s.gyro[2]);
  }
  if (s.has_accel) {
    j["linear_acceleration"] = xyz(s.accel[0], s.accel[1], s.accel[2]);
  }
  if (s.has_internal_time) {
    j["internal_time"] = s.internal_time;
  }
  if (s.has_gps_time) {
    j["gps_time_of_week"] = s.gps_time_of_week;
    j["gps_week"] = s.gps_week;
  }
  return j;
}

Json toJson(const pd0::Ensemble& e) {
  const auto& v = e.variable;
  Json j;
  j["type"] = "dvl";
  j["ensemble_number"] = v.ensemble_number;
  j["instrument_time"] = v.has_time ? v.time : NAN;
  j["coordinate_mode"] = static_cast<int>(e.fixed.frame());
  j["bottom_lock"] = e.bottomLock();
  j["three_beam_solution"] = e.threeBeamSolution();
  j["heading"] = v.heading;
  j["pitch"] = v.pitch;
  j["roll"] = v.roll;
  j["sound_speed"] = v.speed_of_sound;
  j["temperature"] = v.temperature;
  j["salinity"] = v.salinity;
  j["pressure"] = v.has_pressure ? v.pressure : NAN;
  if (e.has_bottom_track) {
    const auto& b = e.bottom_track;
    j["num_good_beams"] = b.validBeams();
    j["range"] = b.range;
    j["bt_velocity"] = b.velocity;
    j["beam_correlation"] = b.correlation;
    j["beam_amplitude"] = b.eval_amplitude;
    j["beam_percent_good"] = b.percent_good;
  }
  if (e.has_velocity) {
    j["num_cells"] = e.velocity.size();
    j["cell_length"] = e.fixed.cell_length;
    j["bin1_distance"] = e.fixed.bin1_distance;
  }
  return j;
}

Json toJson(const paro::PressureSample& s) {
  Json j;
  j["type"] = "fluid_pressure";
  j["fluid_pressure"] = s.pressure;
  j["source_address"] = s.source;
  j["unit"] = paro::unitName(s.unit);
  j["value"] = s.value;
  return j;
}

Json toJson(const psimssb::UsblFix& f) {
  Json j;
  j["type"] = "usbl_fix";
  j["instrument_time_of_day"] = f.has_time ? f.utc_time_of_day : NAN;
  j["transponder_id"] = f.transponder;
  j["status"] = f.status_ok ? 0 : 1;
  j["error_code"] = f.error_code;
  j["coordinate_system"] = std::string(1, f.coord_system);
  j["orientation"] = std::string(1, f.orientation);
  j["filter"] = std::string(1, f.filter);
  j["x"] = f.x;
  j["y"] = f.y;
  j["depth"] = f.depth;
  if (f.coord_system == 'C' && f.orientation == 'H') {
    // FLU (usbl_link) only where the sentence is in the transceiver's own axes.
    double fx = 0;
    double fy = 0;
    double fz = 0;
    f.toFlu(&fx, &fy, &fz);
    j["position"] = xyz(fx, fy, fz);
  }
  j["range"] = f.coord_system == 'C' ? std::sqrt(f.x * f.x + f.y * f.y + f.depth * f.depth) : NAN;
  j["expected_accuracy"] = f.expected_accuracy;
  return j;
}

Json toJson(const pa500::RangeSample& s) {
  // sensor_msgs/Range: +inf means "no return" (REP-117).
  Json j;
  j["type"] = "range";
  j["range"] = s.valid ? Json(s.range) : Json("+inf");
  j["valid"] = s.valid;
  return j;
}

Json toJson(const sonde::SondeSample& s) {
  Json j;
  j["type"] = "sonde_sample";
  j["instrument_time"] = s.has_time ? s.time : NAN;
  j["depth"] = s.depth;
  j["conductivity"] = s.conductivity;
  j["temperature"] = s.temperature;
  j["pressure"] = s.pressure;
  j["ph"] = s.ph;
  j["orp"] = s.orp;
  j["chlorophyll"] = s.chlorophyll;
  j["turbidity"] = s.turbidity;
  j["cdom"] = s.cdom;
  j["ambient_light"] = s.ambient_light;
  j["salinity"] = s.salinity;
  j["specific_conductance"] = s.specific_conductance;
  j["do_saturation"] = s.do_saturation;
  j["do_concentration"] = s.do_concentration;
  j["battery"] = s.battery;
  return j;
}

Json toJson(const copley::Reply& r) {
  Json j;
  j["type"] = "copley_reply";
  switch (r.type) {
    case copley::Reply::Type::kValue:
      j["reply"] = "value";
      j["value"] = r.value;
      break;
    case copley::Reply::Type::kOk:
      j["reply"] = "ok";
      break;
    case copley::Reply::Type::kError:
      j["reply"] = "error";
      j["error_code"] = r.error_code;
      break;
  }
  return j;
}

template <typename Records>
void writeLines(const Records& records, std::ostream& out) {
  for (const auto& r : records) {
    writeLine(toJson(r), out);
  }
}

// The binary protocols: feed and finish both return records (finish: frames complete in the
// buffer at the end of the stream).
const std::vector<mip::AhrsSample>& records(const mip::MipParser::Output& o) { return o.ahrs; }
const std::vector<pd0::Ensemble>& records(const std::vector<pd0::Ensemble>& v) { return v; }

template <typename Parser, typename Output>
class FramedJson : public JsonDecoder {
 public:
  void feed(const std::uint8_t* d, std::size_t n, std::ostream& out) override {
    Output o;
    parser_.feed(d, n, o);
    writeLines(records(o), out);
  }
  void finish(std::ostream& out) override {
    Output o;
    parser_.finish(o);
    writeLines(records(o), out);
  }
  const ParserStats& stats() const override { return parser_.stats(); }

 private:
  Parser parser_;
};

using MipJson = FramedJson<mip::MipParser, mip::MipParser::Output>;
using Pd0Json = FramedJson<pd0::Pd0Parser, std::vector<pd0::Ensemble>>;

// The line protocols: feed(bytes, records), finish() without output (a torn last line is
// only counted).
template <typename Parser, typename Record>
class LineJson : public JsonDecoder {
 public:
  template <typename... Args>
  explicit LineJson(Args&&... args) : parser_(std::forward<Args>(args)...) {}
  void feed(const std::uint8_t* d, std::size_t n, std::ostream& out) override {
    std::vector<Record> v;
    parser_.feed(d, n, v);
    writeLines(v, out);
  }
  void finish(std::ostream&) override { parser_.finish(); }
  const ParserStats& stats() const override { return parser_.stats(); }

 private:
  Parser parser_;
};

using ParoJson = LineJson<paro::ParoParser, paro::PressureSample>;
using PsimssbJson = LineJson<psimssb::PsimssbParser, psimssb::UsblFix>;
using Pa500Json = LineJson<pa500::Pa500Parser, pa500::RangeSample>;
using SondeJson = LineJson<sonde::SondeParser, sonde::SondeSample>;
using CopleyJson = LineJson<copley::CopleyParser, copley::Reply>;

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
