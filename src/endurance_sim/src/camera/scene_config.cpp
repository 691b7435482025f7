#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "endurance_sim/camera/upward_camera_renderer.h"

namespace endurance_sim {
namespace camera {

void loadSceneSpec(const std::string& file, SceneSpec* scene, CameraSpec* camera) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const std::exception& e) {
    throw std::invalid_argument(file + ": cannot read: " + e.what());
  }
  if (!root.IsMap()) {
    throw std::invalid_argument(file + ": expected a map of scene fields");
  }
  using Setter = std::function<void(const std::string&, const YAML::Node&)>;
  auto number = [&](double* out, double lo, double hi, const char* unit) -> Setter {
    return [=](const std::string& key, const YAML::Node& n) {
      double v = 0.0;
      try {
        v = n.as<double>();
      } catch (const std::exception&) {
        throw std::invalid_argument(file + ": field '" + key + "': expected a number [" + unit +
                                    "]");
      }
      if (!(v >= lo) || !(v <= hi)) {
        std::ostringstream os;
        os << file << ": field '" << key << "' = " << v << " " << unit << " is outside [" << lo
           << ", " << hi << "]";
        throw std::invalid_argument(os.str());
      }
      *out = v;
    };
  };
  auto integer = [&](int* out, int lo, int hi) -> Setter {
    return [=](const std::string& key, const YAML::Node& n) {
      double v = 0.0;
      number(&v, lo, hi, "count")(key, n);
      if (v != static_cast<int>(v)) {
        throw std::invalid_argument(file + ": field '" + key + "': expected a whole number");
      }
      *out = static_cast<int>(v);
    };
  };
  auto flag = [&](bool* out) -> Setter {
    return [=](const std::string& key, const YAML::Node& n) {
      try {
        *out = n.as<bool>();
      } catch (const std::exception&) {
        throw std::invalid_argument(file + ": field '" + key + "': expected true or false");
      }
    };
  };
  SceneSpec& s = *scene;
  CameraSpec& c = *camera;
  const std::map<std::string, Setter> fields = {
      {"exposure", number(&c.exposure, 1e-5, 0.5, "s")},
      {"read_noise", number(&c.read_noise, 0.0, 50.0, "grey")},
      {"shot_noise", number(&c.shot_noise, 0.0, 10.0, "grey/grey")},
      {"ice_brightness", number(&s.ice_brightness, 0.0, 1000.0, "grey")},
      {"texture_contrast", number(&s.texture_contrast, 0.0, 2.0, "-")},
      {"hole_brightness", number(&s.hole_brightness, 0.0, 1.0, "-")},
      {"attenuation", number(&s.attenuation, 0.0, 5.0, "1/m")},
      {"backscatter", number(&s.backscatter, 0.0, 255.0, "grey")},
      {"light_radius", number(&s.light_radius, 0.005, 0.5, "m")},
      {"light_level", number(&s.light_level, 0.0, 5000.0, "grey")},
      {"light_glow", number(&s.light_glow, 0.0, 5.0, "-")},
      {"blink_duty", number(&s.blink_duty, 0.05, 0.95, "-")},
      {"glare_offset", number(&s.glare_offset, 0.0, 0.5, "m")},
      {"glare_radius", number(&s.glare_radius, 0.001, 0.2, "m")},
      {"glare_level", number(&s.glare_level, 0.0, 5000.0, "grey")},
      {"sun_spots", integer(&s.sun_spots, 0, 100)},
      {"reflections", integer(&s.reflections, 0, 100)},
      {"distractor_min_range", number(&s.distractor_min_range, 0.0, 19.0, "m")},
      {"distractor_max_range", number(&s.distractor_max_range, 0.0, 19.0, "m")},
      {"sun_spot_min_radius", number(&s.sun_spot_min_radius, 0.001, 2.0, "m")},
      {"sun_spot_max_radius", number(&s.sun_spot_max_radius, 0.001, 2.0, "m")},
      {"sun_spot_min_level", number(&s.sun_spot_min_level, 0.0, 5000.0, "grey")},
      {"sun_spot_max_level", number(&s.sun_spot_max_level, 0.0, 5000.0, "grey")},
      {"glints_per_frame", number(&s.glints_per_frame, 0.0, 50.0, "per frame")},
      {"glint_level", number(&s.glint_level, 0.0, 5000.0, "grey")},
      {"glint_radius_px", number(&s.glint_radius_px, 0.3, 10.0, "px")},
      {"auto_exposure", flag(&s.auto_exposure)},
      {"exposure_target", number(&s.exposure_target, 1.0, 255.0, "grey")},
      {"exposure_time_constant", number(&s.exposure_time_constant, 0.01, 60.0, "s")},
      {"exposure_gain_min", number(&s.exposure_gain_min, 0.01, 100.0, "-")},
      {"exposure_gain_max", number(&s.exposure_gain_max, 0.01, 100.0, "-")},
      {"rim_occlusion", flag(&s.rim_occlusion)},
  };
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const auto it = fields.find(key);
    if (it == fields.end()) {
      throw std::invalid_argument(file + ": unknown field '" + key + "'");
    }
    it->second(key, kv.second);
  }
  const std::string error = UpwardCameraRenderer::validate(c, s);
  if (!error.empty()) {
    throw std::invalid_argument(file + ": " + error);
  }
}

}  // namespace camera
}  // namespace endurance_sim
