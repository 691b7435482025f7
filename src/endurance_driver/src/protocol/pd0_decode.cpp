// PD0 ensemble bytes -> Ensemble: header, data-type offsets, fixed and variable leaders,
// velocity cells, bottom track (manual chapter 13, see pd0.h).
#include "endurance_driver/protocol/pd0.h"

#include <cmath>

#include "endurance_driver/protocol/ascii_util.h"
#include "pd0_bytes.h"

namespace endurance_driver {
namespace protocol {
namespace pd0 {

namespace {

using detail::kCentiDegToRad;
using detail::kNaN;
using detail::s16;
using detail::u16;
using detail::u32;

double mmsToMps(std::int16_t raw) { return raw == kBadVelocity ? kNaN : raw / 1000.0; }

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

}  // namespace pd0
}  // namespace protocol
}  // namespace endurance_driver
