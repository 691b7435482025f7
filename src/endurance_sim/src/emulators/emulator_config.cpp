#include "endurance_sim/emulators/device_models.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "endurance_sim/config_error.h"
#include "model_util.h"

namespace endurance_sim {
namespace emulators {

EmulatorConfig EmulatorConfig::load(const std::string& path) {
  const YamlField root = YamlField::loadFile(path);
  EmulatorConfig c;
  c.seed = static_cast<std::uint32_t>(root["seed"].asDouble(0, 4294967295.0, "", 1));
  const double kTiny = 0.0, kBig = 1.0e4;

  const YamlField a = root["ahrs"];
  c.ahrs.port = portField(a["port"]);
  c.ahrs.rate = a["rate"].asDouble(1.0, 1000.0, "Hz");
  c.ahrs.mount = a["mount"].asVector3(-5.0, 5.0, "m");
  c.ahrs.heading_bias = a["heading_bias"].asDouble(-M_PI, M_PI, "rad");
  c.ahrs.heading_noise = a["heading_noise"].asDouble(kTiny, 1.0, "rad");
  c.ahrs.attitude_noise = a["attitude_noise"].asDouble(kTiny, 1.0, "rad");
  c.ahrs.gyro_noise = a["gyro_noise"].asDouble(kTiny, 1.0, "rad/s");
  c.ahrs.gyro_bias = a["gyro_bias"].asDouble(-1.0, 1.0, "rad/s");
  c.ahrs.accel_noise = a["accel_noise"].asDouble(kTiny, 10.0, "m/s^2");
  c.ahrs.heading_deviation_one_cycle =
      a["heading_deviation_one_cycle"].asDouble(0.0, 0.5, "rad", 0.0);
  c.ahrs.heading_deviation_two_cycle =
      a["heading_deviation_two_cycle"].asDouble(0.0, 0.5, "rad", 0.0);
  c.ahrs.heading_wander = a["heading_wander"].asDouble(0.0, 0.5, "rad", 0.0);
  c.ahrs.heading_wander_tau = a["heading_wander_tau"].asDouble(1.0, 1.0e6, "s", 600.0);
  c.ahrs.heading_error_level = a["heading_error_level"].asDouble(0.0, 10.0, "", 1.0);
  c.ahrs.gyro_bias_instability = a["gyro_bias_instability"].asDouble(0.0, 0.1, "rad/s", 0.0);
  c.ahrs.gyro_bias_tau = a["gyro_bias_tau"].asDouble(1.0, 1.0e6, "s", 300.0);

  const YamlField d = root["dvl"];
  c.dvl.port = portField(d["port"]);
  c.dvl.rate = d["rate"].asDouble(0.1, 50.0, "Hz");
  c.dvl.mount = d["mount"].asVector3(-5.0, 5.0, "m");
  c.dvl.beam_angle = d["beam_angle"].asDouble(10.0, 45.0, "deg");
  c.dvl.velocity_noise = d["velocity_noise"].asDouble(kTiny, 1.0, "m/s");
  c.dvl.scale_factor_bias = d["scale_factor_bias"].asDouble(-0.1, 0.1, "");
  c.dvl.range_noise = d["range_noise"].asDouble(kTiny, 5.0, "m");
  c.dvl.min_range = d["min_range"].asDouble(0.0, 10.0, "m");
  c.dvl.max_range = d["max_range"].asDouble(c.dvl.min_range + 0.1, 1000.0, "m");
  c.dvl.bubbles_dropout = d["bubbles_dropout"].asDouble(0.0, 1.0, "");
  c.dvl.bubbles_velocity_noise = d["bubbles_velocity_noise"].asDouble(kTiny, 5.0, "m/s");
  // 0 (computed from temperature and salinity) or a fixed setting in the RDI EC range.
  c.dvl.sound_speed = d["sound_speed"].asDouble(0.0, 1600.0, "m/s", 0.0);
  if (c.dvl.sound_speed > 0.0 && c.dvl.sound_speed < 1400.0) {
    d["sound_speed"].fail("0 (computed) or 1400..1600 m/s");
  }
  c.dvl.salinity = d["salinity"].asDouble(0.0, 40.0, "PSU", 0.0);
  if (d["misalignment"].exists()) {
    c.dvl.misalignment = d["misalignment"].asVector3(-0.2, 0.2, "rad");
  }

  const YamlField p = root["depth"];
  c.depth.rate = p["rate"].asDouble(0.1, 100.0, "Hz");
  c.depth.resolution = p["resolution"].asDouble(1e-5, 1.0, "m");
  c.depth.noise = p["noise"].asDouble(kTiny, 1.0, "m");
  c.depth.unit = p["unit"].asString();
  if (!paro::unitFromName(c.depth.unit)) {
    p["unit"].fail("a Digiquartz unit name (psi, hPa, mbar, bar, kPa, MPa, inHg, mmHg, mH2O)");
  }
  const YamlField sensors = p["sensors"];
  const std::size_t n =
      sensors.sequenceSize(1, 8, "a sequence of 1 to 8 {name, port, address, mount}");
  for (std::size_t i = 0; i < n; ++i) {
    DepthSensorConfig s;
    s.name = sensors[i]["name"].asString();
    s.port = portField(sensors[i]["port"]);
    s.address = static_cast<int>(sensors[i]["address"].asDouble(1, 98, ""));
    s.mount = sensors[i]["mount"].asVector3(-5.0, 5.0, "m");
    c.depth.sensors.push_back(s);
  }

  const YamlField u = root["usbl"];
  c.usbl.port = portField(u["port"]);
  c.usbl.mount = u["mount"].asVector3(-5.0, 5.0, "m");
  c.usbl.period_min = u["period_min"].asDouble(0.1, 60.0, "s");
  c.usbl.period_max = u["period_max"].asDouble(c.usbl.period_min, 120.0, "s");
  c.usbl.delay_min = u["delay_min"].asDouble(0.0, 10.0, "s");
  c.usbl.delay_max = u["delay_max"].asDouble(c.usbl.delay_min, 10.0, "s");
  c.usbl.horizontal_sigma_base = u["horizontal_sigma_base"].asDouble(kTiny, 100.0, "m");
  c.usbl.horizontal_sigma_factor = u["horizontal_sigma_factor"].asDouble(kTiny, 1.0, "");
  c.usbl.vertical_sigma = u["vertical_sigma"].asDouble(kTiny, 100.0, "m");
  c.usbl.dropout = u["dropout"].asDouble(0.0, 1.0, "");
  c.usbl.multipath_depth = u["multipath_depth"].asDouble(0.0, 100.0, "m");
  c.usbl.multipath_glacier_distance = u["multipath_glacier_distance"].asDouble(0.0, kBig, "m");
  c.usbl.multipath_offset = u["multipath_offset"].asDouble(0.0, 100.0, "m");
  c.usbl.expected_accuracy = u["expected_accuracy"].asBool(true);

  const YamlField l = root["altimeter"];
  c.altimeter.port = portField(l["port"]);
  c.altimeter.rate = l["rate"].asDouble(0.1, 100.0, "Hz");
  c.altimeter.noise = l["noise"].asDouble(kTiny, 5.0, "m");
  c.altimeter.max_range = l["max_range"].asDouble(0.5, 999.0, "m");
  c.altimeter.soft_bottom_depth = l["soft_bottom_depth"].asDouble(0.0, kBig, "m");
  c.altimeter.soft_bottom_dropout = l["soft_bottom_dropout"].asDouble(0.0, 1.0, "");
  c.altimeter.offset_below_sonde = l["offset_below_sonde"].asDouble(0.0, 2.0, "m", 0.0);

  const YamlField s = root["sonde"];
  c.sonde.port = portField(s["port"]);
  c.sonde.rate = s["rate"].asDouble(0.1, 100.0, "Hz");
  c.sonde.columns = s["columns"].asString();
  try {
    sonde::SondeFormat::fromSpec(c.sonde.columns);
  } catch (const std::invalid_argument& e) {
    s["columns"].fail(std::string("a sonde column spec (") + e.what() + ")");
  }
  c.sonde.offset_below_hull = s["offset_below_hull"].asDouble(0.0, 100.0, "m");
  c.sonde.temperature_noise = s["temperature_noise"].asDouble(kTiny, 10.0, "degC");
  c.sonde.conductivity_noise = s["conductivity_noise"].asDouble(kTiny, 10.0, "S/m");
  c.sonde.pressure_noise = s["pressure_noise"].asDouble(kTiny, 1.0e5, "Pa");
  c.sonde.ph_noise = s["ph_noise"].asDouble(kTiny, 1.0, "");
  c.sonde.orp_noise = s["orp_noise"].asDouble(kTiny, 1.0, "V");
  c.sonde.chlorophyll_noise = s["chlorophyll_noise"].asDouble(kTiny, 100.0, "ug/L");
  c.sonde.turbidity_noise = s["turbidity_noise"].asDouble(kTiny, 100.0, "NTU");
  c.sonde.cdom_noise = s["cdom_noise"].asDouble(kTiny, 100.0, "ppb");
  c.sonde.light_noise = s["light_noise"].asDouble(kTiny, 100.0, "umol/m^2/s");

  const YamlField w = root["spooler"];
  c.spooler.port = portField(w["port"]);
  c.spooler.node = static_cast<int>(w["node"].asDouble(-1, 127, "", -1));
  c.spooler.counts_per_meter = w["counts_per_meter"].asDouble(1.0, 1.0e9, "counts/m");
  c.spooler.max_payout = w["max_payout"].asDouble(0.1, 1000.0, "m");
  c.spooler.max_speed = w["max_speed"].asDouble(0.01, 10.0, "m/s");
  c.spooler.idle_current = w["idle_current"].asDouble(0.0, 50.0, "A");
  c.spooler.current_per_speed = w["current_per_speed"].asDouble(0.0, 100.0, "A s/m");
  c.spooler.unloaded_current =
      w["unloaded_current"].asDouble(0.0, c.spooler.idle_current, "A",
                                     std::min(c.spooler.idle_current, c.spooler.unloaded_current));

  const YamlField sn = root["sonar"];
  if (sn.exists()) {
    c.sonar.enabled = true;
    c.sonar.port = portField(sn["port"]);
    c.sonar.baud = sn["baud"].asDouble(300.0, 4.0e6, "bit/s");
    c.sonar.mount_xyz = sn["mount_xyz"].asVector3(-5.0, 5.0, "m");
    c.sonar.mount_rpy = sn["mount_rpy"].asVector3(-M_PI, M_PI, "rad");
    c.sonar.beam_along = sn["beam_along"].asDouble(0.1, 30.0, "deg");
    c.sonar.beam_across = sn["beam_across"].asDouble(0.1, 90.0, "deg");
    c.sonar.rays_along = static_cast<int>(sn["rays_along"].asDouble(1, 15, ""));
    c.sonar.rays_across = static_cast<int>(sn["rays_across"].asDouble(1, 41, ""));
    c.sonar.echo_level = sn["echo_level"].asDouble(0.0, 255.0, "counts");
    c.sonar.edge_gain = sn["edge_gain"].asDouble(0.0, 1.0, "");
    c.sonar.absorption = sn["absorption"].asDouble(0.0, 5.0, "dB/m");
    c.sonar.grazing_limit = sn["grazing_limit"].asDouble(0.0, 90.0, "deg");
    c.sonar.noise_floor = sn["noise_floor"].asDouble(0.0, 255.0, "counts");
    c.sonar.noise = sn["noise"].asDouble(kTiny, 100.0, "counts");
    c.sonar.ringdown = sn["ringdown"].asDouble(0.0, 5.0, "m");
  }

  c.disconnect_duration = root["device_disconnect_duration"].asDouble(0.1, 600.0, "s");
  return c;
}

const std::array<const char*, kFaultCount>& FaultSet::names() {
  static const std::array<const char*, kFaultCount> kNames = {
      "dvl_bubbles",       "dvl_min_range",     "usbl_multipath", "usbl_silence",
      "altimeter_dropout", "device_disconnect", "sonar_dropout"};
  return kNames;
}

bool FaultSet::set(const std::string& name, bool enable, std::string* message) {
  for (std::size_t i = 0; i < kFaultCount; ++i) {
    if (name == names()[i]) {
      active_[i] = enable;
      if (message != nullptr) {
        *message = name + (enable ? " on" : " off");
      }
      return true;
    }
  }
  if (message != nullptr) {
    std::string list;
    for (const char* n : names()) {
      list += (list.empty() ? "" : ", ") + std::string(n);
    }
    *message = "unknown fault '" + name + "'; expected one of: " + list;
  }
  return false;
}

}  // namespace emulators
}  // namespace endurance_sim
