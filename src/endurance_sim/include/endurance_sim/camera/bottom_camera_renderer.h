// The sonde's bottom camera (ROS-free): a downward picture of the lake floor under the sonde, lit
// by the sonde's LED. The floor is the lake world's bathymetry (its height and slope) carrying a
// procedural sediment texture fixed to the floor (multi-octave value noise in map x, y), so
// successive pictures of a cast see the same patch. Radiometry: LED at the camera with a cos^m
// beam, inverse-square spreading, Lambertian floor, Beer-Lambert attenuation out and back;
// without the LED only the (faint) ambient light under the ice; additive sensor noise.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>

#include "endurance_sim/lake_world.h"

namespace endurance_sim {
namespace camera {

struct BottomCameraSpec {
  int width = 640;              // [px]
  int height = 480;             // [px]
  double horizontal_fov = 1.2;  // [rad] ~69 deg, a wide-angle lens behind a flat port
  // Exposure of the lit image: a floor of albedo 0.5 straight below at 1 m (no attenuation) gives
  // 200 * led_gain counts.
  double led_gain = 1.0;
  double led_beam_exponent = 2.0;  // LED radiant intensity ~ cos^m of the off-axis angle
  double attenuation = 0.3;        // [1/m] beam attenuation c of the water (clear lake ~0.1-0.5)
  double ambient = 0.002;          // [-] ambient radiance on the floor, fraction of white
  double noise = 1.5;              // [counts] 1-sigma additive sensor noise
  double texture_scale = 0.4;      // [m] largest sediment feature (octaves at /4 and /16)

  // "" when valid, else a message naming the field and its allowed range.
  std::string validate() const;
};

struct BottomCameraIntrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  // [px] pinhole, no distortion
};

class BottomCameraRenderer {
 public:
  // Throws std::invalid_argument naming the field when `spec` is invalid. `world` must outlive
  // the renderer.
  BottomCameraRenderer(const BottomCameraSpec& spec, const LakeWorld& world, std::uint32_t seed);

  // mono8 image from a camera at `position` (map, z up) looking straight down; the image's x axis
  // points along `yaw` (ENU, from +x), its y axis 90 deg clockwise of it seen from above.
  cv::Mat render(const Eigen::Vector3d& position, double yaw, bool led_on);

  // Albedo [0.3, 0.7] of the sediment at a map point (the texture).
  double albedo(double x, double y) const;

  BottomCameraIntrinsics intrinsics() const { return intrinsics_; }
  const BottomCameraSpec& spec() const { return spec_; }

 private:
  BottomCameraSpec spec_;
  const LakeWorld& world_;
  BottomCameraIntrinsics intrinsics_;
  std::mt19937 rng_;
};

}  // namespace camera
}  // namespace endurance_sim
