#include "endurance_driver/protocol/pd0.h"

#include <cmath>
#include <limits>

#include "endurance_driver/protocol/ascii_util.h"

namespace endurance_driver {
namespace protocol {
namespace pd0 {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kCentiDegToRad = M_PI / 18000.0;

std::uint16_t u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::int16_t s16(const std::uint8_t* p) { return static_cast<std::int16_t>(u16(p)); }
std::uint32_t u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(u16(p)) | (static_cast<std::uint32_t>(u16(p + 2)) << 16);
}

void put8(std::vector<std::uint8_t>& v, std::size_t at, unsigned x) {
  v[at] = static_cast<std::uint8_t>(x);
}
void put16(std::vector<std::uint8_t>& v, std::size_t at, unsigned x) {
  v[at] = static_cast<std::uint8_t>(x & 0xFF);
  v[at + 1] = static_cast<std::uint8_t>((x >> 8) & 0xFF);
}
void put32(std::vector<std::uint8_t>& v, std::size_t at, std::uint32_t x) {
  put16(v, at, x & 0xFFFF);
  put16(v, at + 2, x >> 16);
}

double mmsToMps(std::int16_t raw) { return raw == kBadVelocity ? kNaN : raw / 1000.0; }

std::int16_t mpsToMms(double v) {
  if (!std::isfinite(v)) {
    return kBadVelocity;
  }
  const double mm = std::round(v * 1000.0);
  if (mm <= -32767.0) {
    return -32767;
  }
  if (mm >= 32767.0) {
    return 32767;
  }
  return static_cast<std::int16_t>(mm);
}

unsigned clampU(double x, double max) {
  if (!std::isfinite(x) || x <= 0.0) {
    return 0;
  }
  return static_cast<unsigned>(std::round(std::min(x, max)));
}

std::uint16_t checksum(const std::uint8_t* p, std::size_t n) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += p[i];
  }
  return static_cast<std::uint16_t>(sum & 0xFFFF);
}

void decodeFixed(const std::uint8_t* p, std::size_t len, FixedLeader& f) {
  f.firmware_version = p[2];
  f.firmware_revision = p[3];
  f.system_configuration = u16(p + 4);
  f.lag_length = p[7];
  f.num_beams = p[8];
  f.num_cells = p[9];
  f.pings_per_ensemble = u16(p + 10);
  f.cell_length = u16(p + 12) / 100.0;
  f.blank_after_transmit = u16(p + 14) / 100.0;
  f.profiling_mode = p[16];
  f.low_corr_threshold = p[17];
  f.code_repetitions = p[18];
  f.percent_good_min = p[19];
  f.error_velocity_max = u16(p + 20) / 1000.0;
  f.time_per_ping = p[22] * 60.0 + p[23] + p[24] / 100.0;
  f.coord_transform = p[25];
  f.heading_alignment = s16(p + 26) * kCentiDegToRad;
  f.heading_bias = s16(p + 28) * kCentiDegToRad;
  f.sensor_source = p[30];
  f.sensors_available = p[31];
  f.bin1_distance = u16(p + 32) / 100.0;
  f.transmit_pulse_length = u16(p + 34) / 100.0;
  f.false_target_threshold = p[38];
  f.transmit_lag_distance = u16(p + 40) / 100.0;
  if (len >= 58) {
    f.serial_number = u32(p + 54);
  }
  if (len >= 59) {
    f.beam_angle = p[58];
  }
}

void decodeVariable(const std::uint8_t* p, std::size_t len, VariableLeader& v) {
  v.ensemble_number = u16(p + 2) | (static_cast<std::uint32_t>(p[11]) << 16);
  v.bit_result = u16(p + 12);
  v.speed_of_sound = u16(p + 14);
  v.transducer_depth = u16(p + 16) / 10.0;
  v.raw_heading_u = u16(p + 18);
  v.raw_pitch = s16(p + 20);
  v.raw_roll = s16(p + 22);
  v.heading = v.raw_heading_u * kCentiDegToRad;
  v.pitch = v.raw_pitch * kCentiDegToRad;
  v.roll = v.raw_roll * kCentiDegToRad;
  v.salinity = u16(p + 24);
  v.raw_temperature = s16(p + 26);
  v.temperature = v.raw_temperature / 100.0;
  if (len >= 46) {
    v.error_status_word = u32(p + 42);
  }
  if (len >= 56) {
    v.raw_pressure = u32(p + 48);
    v.pressure = v.raw_pressure * 10.0;
    v.pressure_variance = u32(p + 52);
    v.has_pressure = true;
  }
  int year = 0;
  int month = 0;
  int day = 0;
  int hour = 0;
  int minute = 0;
  int second = 0;
  int hundredths = 0;
  if (len >= 65 && p[57] >= 19 && p[57] <= 21) {
    year = p[57] * 100 + p[58];
    month = p[59];
    day = p[60];
    hour = p[61];
    minute = p[62];
    second = p[63];
    hundredths = p[64];
  } else {
    // Pre-Y2K clock: two-digit year (RDI: 80..99 -> 19xx).
    year = p[4] + (p[4] >= 80 ? 1900 : 2000);
    month = p[5];
    day = p[6];
    hour = p[7];
    minute = p[8];
    second = p[9];
    hundredths = p[10];
  }
  v.rtc_year = year;
  v.rtc_month = month;
  v.rtc_day = day;
  v.rtc_hour = hour;
  v.rtc_minute = minute;
  v.rtc_second = second + hundredths / 100.0;
  v.has_time = month >= 1 && month <= 12 && day >= 1 && day <= 31 && hour < 24 && minute < 60 &&
               second < 61 && hundredths < 100;
  v.time = v.has_time ? unixTime(year, month, day, hour, minute, v.rtc_second) : 0.0;
}

void decodeBottomTrack(const std::uint8_t* p, std::size_t len, BottomTrack& b) {
  b.pings_per_ensemble = u16(p + 2);
  b.delay_before_reacquire = u16(p + 4);
  b.corr_mag_min = p[6];
  b.eval_amp_min = p[7];
  b.percent_good_min = p[8];
  b.mode = p[9];
  b.error_velocity_max = u16(p + 10);
  for (int i = 0; i < 4; ++i) {
    b.raw_range[i] = u16(p + 16 + 2 * i);
    b.raw_velocity[i] = s16(p + 24 + 2 * i);
    b.correlation[i] = p[32 + i];
    b.eval_amplitude[i] = p[36 + i];
    b.percent_good[i] = p[40 + i];
  }
  if (len >= 70) {
    b.ref_layer_min = u16(p + 44);
    b.ref_layer_near = u16(p + 46);
    b.ref_layer_far = u16(p + 48);
    for (int i = 0; i < 4; ++i) {
      b.ref_layer_velocity[i] = s16(p + 50 + 2 * i);
      b.ref_correlation[i] = p[58 + i];
      b.ref_intensity[i] = p[62 + i];
      b.ref_percent_good[i] = p[66 + i];
    }
  }
  if (len >= 77) {
    b.max_depth = u16(p + 70);
    for (int i = 0; i < 4; ++i) {
      b.rssi[i] = p[72 + i];
    }
    b.gain = p[76];
  }
  if (len >= 81) {
    for (int i = 0; i < 4; ++i) {
      b.raw_range[i] |= static_cast<std::uint32_t>(p[77 + i]) << 16;
    }
  }
  for (int i = 0; i < 4; ++i) {
    b.range[i] = b.raw_range[i] == 0 ? kNaN : b.raw_range[i] / 100.0;
    b.velocity[i] = mmsToMps(b.raw_velocity[i]);
  }
}

}  // namespace

int FixedLeader::configBeamAngleDeg() const {
  switch ((system_configuration >> 8) & 3) {
    case 0:
      return 15;
    case 1:
      return 20;
    case 2:
      return 30;
    default:
      return 0;
  }
}

int BottomTrack::validBeams() const {
  int n = 0;
  for (int i = 0; i < 4; ++i) {
    if (raw_range[i] != 0) {
      ++n;
    }
  }
  return n;
}

bool Ensemble::bottomLock() const {
  if (!has_bottom_track) {
    return false;
  }
  const auto& v = bottom_track.velocity;
  if (fixed.frame() == CoordinateFrame::kBeam) {
    int good = 0;
    for (double x : v) {
      good += std::isfinite(x) ? 1 : 0;
    }
    return good >= 3;
  }
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

bool Ensemble::threeBeamSolution() const {
  return has_bottom_track && bottom_track.validBeams() == 3 && bottomLock();
}

bool vehicleVelocityFlu(const Ensemble& e, std::array<double, 3>* v) {
  const bool body =
      e.fixed.frame() == CoordinateFrame::kShip || e.fixed.frame() == CoordinateFrame::kInstrument;
  if (!body || !e.bottomLock()) {
    return false;
  }
  const auto& b = e.bottom_track.velocity;
  (*v)[0] = -b[1];  // forward
  (*v)[1] = b[0];   // left = -starboard, negated
  (*v)[2] = -b[2];  // up
  return true;
}

double beamAngle(const Ensemble& e, double fallback) {
  if (e.fixed.beam_angle > 0) {
    return e.fixed.beam_angle * M_PI / 180.0;
  }
  const int cfg = e.fixed.configBeamAngleDeg();
  return cfg > 0 ? cfg * M_PI / 180.0 : fallback;
}

std::array<std::array<double, 3>, 4> beamUnitVectorsFlu(double beam_angle) {
  const double s = std::sin(beam_angle);
  const double c = std::cos(beam_angle);
  return {{{0.0, -s, -c}, {0.0, s, -c}, {s, 0.0, -c}, {-s, 0.0, -c}}};
}

double altitude(const Ensemble& e) {
  if (!e.has_bottom_track) {
    return kNaN;
  }
  double sum = 0.0;
  int n = 0;
  for (double r : e.bottom_track.range) {
    if (std::isfinite(r)) {
      sum += r;
      ++n;
    }
  }
  return n > 0 ? sum / n : kNaN;
}

double slantRange(double vertical_range, double beam_angle) {
  return vertical_range / std::cos(beam_angle);
}

bool decodeEnsemble(const std::uint8_t* data, std::size_t n, Ensemble& out, std::string* error) {
  auto fail = [error](const char* why) {
    if (error != nullptr) {
      *error = why;
    }
    return false;
  };
  out = Ensemble{};
  if (n < 6 || u16(data) != kHeaderId) {
    return fail("header id is not 0x7F7F");
  }
  const std::size_t num_types = data[5];
  if (num_types == 0 || num_types > kMaxDataTypes || 6 + 2 * num_types > n) {
    return fail("number of data types out of range");
  }
  std::vector<std::size_t> offsets(num_types);
  for (std::size_t i = 0; i < num_types; ++i) {
    offsets[i] = u16(data + 6 + 2 * i);
    if (offsets[i] < 6 + 2 * num_types || offsets[i] + 2 > n ||
        (i > 0 && offsets[i] <= offsets[i - 1])) {
      return fail("data type offset out of range");
    }
  }
  bool has_fixed = false;
  for (std::size_t i = 0; i < num_types; ++i) {
    const std::uint8_t* p = data + offsets[i];
    const std::size_t len = (i + 1 < num_types ? offsets[i + 1] : n) - offsets[i];
    const std::uint16_t id = u16(p);
    out.data_type_ids.push_back(id);
    if (id == kFixedLeaderId) {
      if (len < 42) {
        return fail("fixed leader shorter than 42 bytes");
      }
      decodeFixed(p, len, out.fixed);
      has_fixed = true;
    } else if (id == kVariableLeaderId) {
      if (len < 28) {
        return fail("variable leader shorter than 28 bytes");
      }
      decodeVariable(p, len, out.variable);
    } else if (id == kVelocityId) {
      if (!has_fixed) {
        return fail("velocity before fixed leader");
      }
      const std::size_t beams = out.fixed.num_beams;
      const std::size_t cells = out.fixed.num_cells;
      if (beams == 0 || beams > 4 || len < 2 + 2 * beams * cells) {
        return fail("velocity block shorter than cells x beams");
      }
      out.has_velocity = true;
      out.raw_velocity.resize(cells);
      out.velocity.resize(cells);
      for (std::size_t c = 0; c < cells; ++c) {
        for (std::size_t b = 0; b < 4; ++b) {
          const std::int16_t raw = b < beams ? s16(p + 2 + 2 * (c * beams + b)) : kBadVelocity;
          out.raw_velocity[c][b] = raw;
          out.velocity[c][b] = mmsToMps(raw);
        }
      }
    } else if (id == kBottomTrackId) {
      if (len < 44) {
        return fail("bottom track shorter than 44 bytes");
      }
      decodeBottomTrack(p, len, out.bottom_track);
      out.has_bottom_track = true;
    }
  }
  if (!has_fixed) {
    return fail("no fixed leader");
  }
  return true;
}

void Pd0Parser::finish(std::vector<Ensemble>& out) {
  parse(out, true);
  stats_.bytes_discarded += buf_.size();
  buf_.clear();
  torn_remaining_ = 0;
}

void Pd0Parser::feed(const std::uint8_t* data, std::size_t n, std::vector<Ensemble>& out) {
  buf_.append(data, n);
  parse(out, false);
}

void Pd0Parser::parse(std::vector<Ensemble>& out, bool flushing) {
  auto drop = [this](std::size_t k) {
    stats_.bytes_discarded += k;
    suspect_remaining_ = suspect_remaining_ > k ? suspect_remaining_ - k : 0;
    torn_remaining_ = torn_remaining_ > k ? torn_remaining_ - k : 0;
    buf_.consume(k);
  };
  while (buf_.size() >= 2) {
    const std::uint8_t* p = buf_.data();
    if (p[0] != 0x7F || p[1] != 0x7F) {
      std::size_t skip = 1;
      while (skip + 1 < buf_.size() && !(p[skip] == 0x7F && p[skip + 1] == 0x7F)) {
        ++skip;
      }
      if (skip + 1 >= buf_.size()) {
        skip = p[buf_.size() - 1] == 0x7F ? buf_.size() - 1 : buf_.size();
      }
      if (!hunting_) {
        ++stats_.resyncs;
        hunting_ = true;
      }
      drop(skip);
      continue;
    }
    auto tornAtEnd = [this, &drop](std::size_t claimed) {
      // End of stream inside a frame: count it once, then look for frames inside it.
      if (torn_remaining_ == 0) {
        ++stats_.truncated;
        torn_remaining_ = claimed;
      }
      hunting_ = false;
      drop(1);
    };
    if (buf_.size() < 6) {
      if (!flushing) {
        return;
      }
      tornAtEnd(buf_.size());
      continue;
    }
    const std::size_t nbytes = u16(p + 2);
    const std::size_t num_types = p[5];
    if (nbytes < 6 + 2 * num_types || num_types == 0 || num_types > kMaxDataTypes ||
        nbytes > max_ensemble_bytes_) {
      // Not a plausible header: a 0x7F7F pair inside junk or data.
      hunting_ = false;
      drop(1);
      continue;
    }
    // Reject a bogus header (a 0x7F7F pair inside junk) as early as the bytes allow, rather
    // than waiting for the length it claims: offsets must increase inside the ensemble and
    // the first data type must be the fixed leader.
    bool bogus = false;
    const std::size_t header_len = 6 + 2 * num_types;
    if (buf_.size() >= header_len) {
      std::size_t prev = 0;
      for (std::size_t i = 0; i < num_types && !bogus; ++i) {
        const std::size_t off = u16(p + 6 + 2 * i);
        bogus = off < header_len || off + 2 > nbytes || off <= prev;
        prev = off;
      }
      const std::size_t first = u16(p + 6);
      if (!bogus && buf_.size() >= first + 2) {
        bogus = u16(p + first) != kFixedLeaderId;
      }
    }
    if (bogus) {
      hunting_ = false;
      drop(1);
      continue;
    }
    if (buf_.size() < nbytes + 2) {
      if (!flushing) {
        return;  // wait for the rest of the ensemble
      }
      tornAtEnd(nbytes + 2);
      continue;
    }
    const bool sum_ok = checksum(p, nbytes) == u16(p + nbytes);
    Ensemble ens;
    std::string why;
    if (!sum_ok || !decodeEnsemble(p, nbytes, ens, &why)) {
      if (!sum_ok) {
        ++stats_.checksum_failures;
      } else {
        ++stats_.malformed;
      }
      hunting_ = false;
      drop(1);
      suspect_remaining_ = nbytes + 1;
      continue;
    }
    if (suspect_remaining_ > 0) {
      if (stats_.checksum_failures > 0) {
        --stats_.checksum_failures;
      }
      ++stats_.truncated;
      suspect_remaining_ = 0;
    }
    hunting_ = false;
    ++stats_.frames_ok;
    out.push_back(std::move(ens));
    buf_.consume(nbytes + 2);
  }
}

std::vector<std::uint8_t> encodeEnsemble(const Ensemble& e) {
  const FixedLeader& f = e.fixed;
  const VariableLeader& v = e.variable;
  const std::size_t beams = f.num_beams == 0 ? 4 : std::min<std::size_t>(f.num_beams, 4);
  const std::size_t cells = e.has_velocity ? e.velocity.size() : 0;
  std::vector<std::size_t> sizes{59, 65};
  std::vector<std::uint16_t> ids{kFixedLeaderId, kVariableLeaderId};
  if (e.has_velocity) {
    sizes.push_back(2 + 2 * beams * cells);
    ids.push_back(kVelocityId);
  }
  if (e.has_bottom_track) {
    sizes.push_back(85);
    ids.push_back(kBottomTrackId);
  }
  const std::size_t header = 6 + 2 * ids.size();
  std::size_t total = header;
  std::vector<std::size_t> offsets;
  for (std::size_t s : sizes) {
    offsets.push_back(total);
    total += s;
  }
  std::vector<std::uint8_t> out(total + 2, 0);
  put16(out, 0, kHeaderId);
  put16(out, 2, static_cast<unsigned>(total));
  put8(out, 5, static_cast<unsigned>(ids.size()));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    put16(out, 6 + 2 * i, static_cast<unsigned>(offsets[i]));
    put16(out, offsets[i], ids[i]);
  }
  std::size_t o = offsets[0];
  put8(out, o + 2, f.firmware_version);
  put8(out, o + 3, f.firmware_revision);
  put16(out, o + 4, f.system_configuration);
  put8(out, o + 7, f.lag_length);
  put8(out, o + 8, static_cast<unsigned>(beams));
  put8(out, o + 9, static_cast<unsigned>(e.has_velocity ? cells : f.num_cells));
  put16(out, o + 10, f.pings_per_ensemble);
  put16(out, o + 12, clampU(f.cell_length * 100.0, 65535));
  put16(out, o + 14, clampU(f.blank_after_transmit * 100.0, 65535));
  put8(out, o + 16, f.profiling_mode);
  put8(out, o + 17, f.low_corr_threshold);
  put8(out, o + 18, f.code_repetitions);
  put8(out, o + 19, f.percent_good_min);
  put16(out, o + 20, clampU(f.error_velocity_max * 1000.0, 65535));
  put8(out, o + 25, f.coord_transform);
  put16(out, o + 26, static_cast<unsigned>(std::lround(f.heading_alignment / kCentiDegToRad)));
  put16(out, o + 28, static_cast<unsigned>(std::lround(f.heading_bias / kCentiDegToRad)));
  put8(out, o + 30, f.sensor_source);
  put8(out, o + 31, f.sensors_available);
  put16(out, o + 32, clampU(f.bin1_distance * 100.0, 65535));
  put16(out, o + 34, clampU(f.transmit_pulse_length * 100.0, 65535));
  put8(out, o + 38, f.false_target_threshold);
  put16(out, o + 40, clampU(f.transmit_lag_distance * 100.0, 65535));
  put32(out, o + 54, f.serial_number);
  put8(out, o + 58, f.beam_angle);

  o = offsets[1];
  put16(out, o + 2, v.ensemble_number & 0xFFFF);
  put8(out, o + 11, (v.ensemble_number >> 16) & 0xFF);
  int year = 2000;
  int month = 1;
  int day = 1;
  int hour = 0;
  int minute = 0;
  int hundredths_total = 0;
  if (v.has_time) {
    const double t = std::floor(v.time * 100.0 + 0.5) / 100.0;
    const auto days = static_cast<std::int64_t>(std::floor(t / 86400.0));
    civilFromDays(days, &year, &month, &day);
    const double sod = t - static_cast<double>(days) * 86400.0;
    hundredths_total = static_cast<int>(std::lround(sod * 100.0));
    hour = hundredths_total / 360000;
    minute = (hundredths_total / 6000) % 60;
  }
  const int second = (hundredths_total / 100) % 60;
  const int hundredths = hundredths_total % 100;
  put8(out, o + 4, static_cast<unsigned>(year % 100));
  put8(out, o + 5, static_cast<unsigned>(month));
  put8(out, o + 6, static_cast<unsigned>(day));
  put8(out, o + 7, static_cast<unsigned>(hour));
  put8(out, o + 8, static_cast<unsigned>(minute));
  put8(out, o + 9, static_cast<unsigned>(second));
  put8(out, o + 10, static_cast<unsigned>(hundredths));
  put16(out, o + 12, v.bit_result);
  put16(out, o + 14, clampU(v.speed_of_sound, 65535));
  put16(out, o + 16, clampU(v.transducer_depth * 10.0, 65535));
  double heading_cd = std::fmod(v.heading / kCentiDegToRad, 36000.0);
  if (heading_cd < 0) {
    heading_cd += 36000.0;
  }
  put16(out, o + 18, static_cast<unsigned>(std::lround(heading_cd)) % 36000);
  put16(out, o + 20, static_cast<unsigned>(std::lround(v.pitch / kCentiDegToRad)));
  put16(out, o + 22, static_cast<unsigned>(std::lround(v.roll / kCentiDegToRad)));
  put16(out, o + 24, clampU(v.salinity, 65535));
  put16(out, o + 26, static_cast<unsigned>(std::lround(v.temperature * 100.0)));
  put32(out, o + 42, v.error_status_word);
  put32(out, o + 48, clampU(v.pressure / 10.0, 4294967295.0));
  put32(out, o + 52, v.pressure_variance);
  put8(out, o + 57, static_cast<unsigned>(year / 100));
  put8(out, o + 58, static_cast<unsigned>(year % 100));
  put8(out, o + 59, static_cast<unsigned>(month));
  put8(out, o + 60, static_cast<unsigned>(day));
  put8(out, o + 61, static_cast<unsigned>(hour));
  put8(out, o + 62, static_cast<unsigned>(minute));
  put8(out, o + 63, static_cast<unsigned>(second));
  put8(out, o + 64, static_cast<unsigned>(hundredths));

  std::size_t k = 2;
  if (e.has_velocity) {
    o = offsets[k++];
    for (std::size_t c = 0; c < cells; ++c) {
      for (std::size_t b = 0; b < beams; ++b) {
        put16(out, o + 2 + 2 * (c * beams + b),
              static_cast<std::uint16_t>(mpsToMms(e.velocity[c][b])));
      }
    }
  }
  if (e.has_bottom_track) {
    const BottomTrack& b = e.bottom_track;
    o = offsets[k++];
    put16(out, o + 2, b.pings_per_ensemble);
    put16(out, o + 4, b.delay_before_reacquire);
    put8(out, o + 6, b.corr_mag_min);
    put8(out, o + 7, b.eval_amp_min);
    put8(out, o + 8, b.percent_good_min);
    put8(out, o + 9, b.mode);
    put16(out, o + 10, b.error_velocity_max);
    for (std::size_t i = 0; i < 4; ++i) {
      const unsigned cm = clampU(b.range[i] * 100.0, 16777215.0);
      put16(out, o + 16 + 2 * i, cm & 0xFFFF);
      put16(out, o + 24 + 2 * i, static_cast<std::uint16_t>(mpsToMms(b.velocity[i])));
      put8(out, o + 32 + i, b.correlation[i]);
      put8(out, o + 36 + i, b.eval_amplitude[i]);
      put8(out, o + 40 + i, b.percent_good[i]);
      put16(out, o + 50 + 2 * i, static_cast<std::uint16_t>(b.ref_layer_velocity[i]));
      put8(out, o + 58 + i, b.ref_correlation[i]);
      put8(out, o + 62 + i, b.ref_intensity[i]);
      put8(out, o + 66 + i, b.ref_percent_good[i]);
      put8(out, o + 72 + i, b.rssi[i]);
      put8(out, o + 77 + i, (cm >> 16) & 0xFF);
    }
    put16(out, o + 44, b.ref_layer_min);
    put16(out, o + 46, b.ref_layer_near);
    put16(out, o + 48, b.ref_layer_far);
    put16(out, o + 70, b.max_depth);
    put8(out, o + 76, b.gain);
  }
  put16(out, total, checksum(out.data(), total));
  return out;
}

}  // namespace pd0
}  // namespace protocol
}  // namespace endurance_driver
