// Ensemble -> PD0 bytes (the device emulators and the round-trip tests use it).
#include "endurance_driver/protocol/pd0.h"

#include <algorithm>
#include <cmath>

#include "endurance_driver/protocol/ascii_util.h"
#include "pd0_bytes.h"

namespace endurance_driver {
namespace protocol {
namespace pd0 {

namespace {

using detail::checksum;
using detail::kCentiDegToRad;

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

}  // namespace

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
