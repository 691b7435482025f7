#include "endurance_sim/camera/bottom_camera_renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace endurance_sim {
namespace camera {
namespace {

// Deterministic lattice value in [0, 1) for integer coordinates (a 2-D integer hash).
double latticeValue(std::int64_t i, std::int64_t j, std::uint32_t octave) {
  std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^
                    static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full ^
                    (static_cast<std::uint64_t>(octave) + 1u) * 0x165667B19E3779F9ull;
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) / 9007199254740992.0;  // 2^53
}

// Smooth value noise in [0, 1) at (x, y) / scale.
double valueNoise(double x, double y, double scale, std::uint32_t octave) {
  const double u = x / scale, v = y / scale;
  const double fu = std::floor(u), fv = std::floor(v);
  const auto i = static_cast<std::int64_t>(fu), j = static_cast<std::int64_t>(fv);
  auto smooth = [](double t) { return t * t * (3.0 - 2.0 * t); };
  const double su = smooth(u - fu), sv = smooth(v - fv);
  const double a = latticeValue(i, j, octave), b = latticeValue(i + 1, j, octave);
  const double c = latticeValue(i, j + 1, octave), d = latticeValue(i + 1, j + 1, octave);
  return (a * (1 - su) + b * su) * (1 - sv) + (c * (1 - su) + d * su) * sv;
}

void check(std::ostringstream& os, const char* name, double value, double lo, double hi) {
  if (os.tellp() == 0 && !(std::isfinite(value) && value >= lo && value <= hi)) {
    os << "bottom camera field '" << name << "' = " << value << " outside [" << lo << ", " << hi
       << "]";
  }
}

}  // namespace

std::string BottomCameraSpec::validate() const {
  std::ostringstream os;
  check(os, "width", width, 16, 8192);
  check(os, "height", height, 16, 8192);
  check(os, "horizontal_fov", horizontal_fov, 0.1, 2.6);
  check(os, "led_gain", led_gain, 0.0, 100.0);
  check(os, "led_beam_exponent", led_beam_exponent, 0.0, 50.0);
  check(os, "attenuation", attenuation, 0.0, 10.0);
  check(os, "ambient", ambient, 0.0, 1.0);
  check(os, "noise", noise, 0.0, 100.0);
  check(os, "texture_scale", texture_scale, 0.01, 100.0);
  return os.str();
}

BottomCameraRenderer::BottomCameraRenderer(const BottomCameraSpec& spec, const LakeWorld& world,
                                           std::uint32_t seed)
    : spec_(spec), world_(world), rng_(seed) {
  const std::string error = spec.validate();
  if (!error.empty()) {
    throw std::invalid_argument(error);
  }
  intrinsics_.fx = 0.5 * spec_.width / std::tan(0.5 * spec_.horizontal_fov);
  intrinsics_.fy = intrinsics_.fx;  // square pixels
  intrinsics_.cx = 0.5 * (spec_.width - 1);
  intrinsics_.cy = 0.5 * (spec_.height - 1);
}

double BottomCameraRenderer::albedo(double x, double y) const {
  // Three octaves of sediment: patches, ripples, grains.
  const double s = spec_.texture_scale;
  const double n = 0.55 * valueNoise(x, y, s, 0) + 0.30 * valueNoise(x, y, s / 4.0, 1) +
                   0.15 * valueNoise(x, y, s / 16.0, 2);
  return 0.3 + 0.4 * n;
}

cv::Mat BottomCameraRenderer::render(const Eigen::Vector3d& position, double yaw, bool led_on) {
  cv::Mat image(spec_.height, spec_.width, CV_8UC1);
  // Camera axes in map: optical z straight down, x along yaw, y = z cross x.
  const Eigen::Vector3d ez(0.0, 0.0, -1.0);
  const Eigen::Vector3d ex(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d ey = ez.cross(ex);
  // The floor's slope is that of the 10 m bathymetry grid: one normal for the patch in view.
  const Eigen::Vector2d g = world_.depthGradientAt(position.x(), position.y());
  const Eigen::Vector3d normal = Eigen::Vector3d(g.x(), g.y(), 1.0).normalized();  // z up
  const double below = position.z() - world_.bottomZ(position.x(), position.y());
  std::normal_distribution<double> noise(0.0, spec_.noise > 0.0 ? spec_.noise : 1.0);
  const double c = spec_.attenuation;
  for (int v = 0; v < spec_.height; ++v) {
    auto* row = image.ptr<std::uint8_t>(v);
    for (int u = 0; u < spec_.width; ++u) {
      const Eigen::Vector3d d = (ex * ((u - intrinsics_.cx) / intrinsics_.fx) +
                                 ey * ((v - intrinsics_.cy) / intrinsics_.fy) + ez)
                                    .normalized();
      double value = 0.0;
      if (below > 0.0) {
        // Ray onto the height field: fixed-point iterations from the depth straight below.
        double t = below / -d.z();
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d p = position + t * d;
          t = (position.z() - world_.bottomZ(p.x(), p.y())) / -d.z();
        }
        const Eigen::Vector3d hit = position + t * d;
        const double r = std::max(1e-3, t);  // [m] range to the floor
        const double a = albedo(hit.x(), hit.y());
        const double cos_incidence = std::max(0.0, -d.dot(normal));
        // Counts: ambient as a fraction of white; the LED normalised to 200 * led_gain for an
        // albedo of 0.5 at 1 m straight below (attenuation counted beyond that metre).
        value = 255.0 * spec_.ambient * a;
        if (led_on) {
          const double cos_axis = std::max(0.0, -d.z());  // off the LED's (downward) axis
          value += 400.0 * spec_.led_gain * a * std::pow(cos_axis, spec_.led_beam_exponent) *
                   cos_incidence * std::exp(-2.0 * c * (r - 1.0)) / (r * r);
        }
      }
      if (spec_.noise > 0.0) {
        value += noise(rng_);
      }
      row[u] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
  return image;
}

}  // namespace camera
}  // namespace endurance_sim
