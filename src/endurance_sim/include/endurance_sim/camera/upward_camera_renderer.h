#pragma once

// Upward-looking camera under the ice (ROS-free, OpenCV): the ice underside seen from below,
// the melt hole, the blinking target light hanging above the hole and looking down the shaft,
// persistent distractors, sensor noise, motion blur and attenuation with distance. Each frame
// also returns where the light truly is in the image, as a person labelling by hand would mark
// it (only while it is lit and visible).

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace endurance_sim {
namespace camera {

struct CameraSpec {
  int width = 640;           // [px]
  int height = 480;          // [px]
  double fx = 500.0;         // [px]
  double fy = 500.0;         // [px]
  double cx = 319.5;         // [px]
  double cy = 239.5;         // [px]
  double exposure = 0.008;   // [s] shutter open time (blink and motion blur integrate over it)
  double read_noise = 2.0;   // [grey] 1-sigma
  double shot_noise = 0.05;  // [grey per grey] variance added per unit of signal
};

struct SceneSpec {
  double hole_x = 0.0;                 // [m] map x of the shaft axis
  double hole_y = 0.0;                 // [m] map y
  double hole_radius = 1.0;            // [m]
  double ice_depth = 3.5;              // [m] depth of the ice underside (ice draft)
  double ice_brightness = 110;         // [grey] ice underside radiance seen from 0 m
  double texture_contrast = 0.3;       // [-] relative brightness variation of the ice
  double hole_brightness = 0.25;       // [-] the covered shaft relative to the ice
  double attenuation = 0.12;           // [1/m] of the water
  double backscatter = 12.0;           // [grey] water glow added everywhere
  double light_depth = -0.5;           // [m] target light depth (< 0: above the water in the shaft)
  double light_radius = 0.04;          // [m] lit lens radius
  double light_level = 900.0;          // [grey] lens radiance before attenuation (saturates)
  double light_glow = 0.35;            // [-] halo around the lens relative to it
  double blink_hz = 1.0;               // [Hz]
  double blink_phase = 0.0;            // [cycles] not tied to the camera clock
  double blink_duty = 0.5;             // [-] lit share of a period
  double glare_offset = 0.02;          // [m] specular glare on the dark lens, from its centre
  double glare_radius = 0.01;          // [m]
  double glare_level = 600.0;          // [grey] before attenuation (sky seen in the glass)
  int sun_spots = 5;                   // bright patches where the ice is thin
  int reflections = 8;                 // small specular reflections on ice crystals
  double distractor_min_range = 1.15;  // [m] from the axis (on the ice, outside the hole)
  double distractor_max_range = 2.5;   // [m]
  // Sun patches (thin ice): semi-axis and radiance ranges, drawn uniformly.
  double sun_spot_min_radius = 0.05;  // [m]
  double sun_spot_max_radius = 0.2;   // [m]
  double sun_spot_min_level = 500.0;  // [grey] before attenuation
  double sun_spot_max_level = 900.0;  // [grey]
  /// Transient specular glints (sun on ice crystals, particles): a Poisson number per frame,
  /// each a small bright dot for one frame at a random place. 0 = none.
  double glints_per_frame = 0.0;
  double glint_level = 700.0;     // [grey]
  double glint_radius_px = 1.2;   // [px] upper bound of the dot radius
  /// Auto exposure: the sensor gain follows target / (mean of the previous frame) with a first
  /// order lag, so the picture brightens under the hole's shadow and darkens over sunlit ice.
  bool auto_exposure = false;
  double exposure_target = 90.0;        // [grey] mean image level the gain aims at
  double exposure_time_constant = 0.5;  // [s]
  double exposure_gain_min = 0.5;       // [-]
  double exposure_gain_max = 3.0;       // [-]
  /// Per-pixel visibility of the lamp through the shaft: a lamp near the rim is partly hidden
  /// (its visible part only is drawn). false = the lamp is drawn whole or not at all.
  bool rim_occlusion = false;
  unsigned seed = 1;
};

/// Reads the scene's optional keys from a YAML map (the keys named as the fields above; unknown
/// keys are refused). Throws naming the file, the field and its allowed range.
void loadSceneSpec(const std::string& file, SceneSpec* scene, CameraSpec* camera);

/// Vehicle state for one frame; the camera is at the vehicle origin looking straight up, the
/// top of the image toward base_link +x.
struct CameraPose {
  double x = 0.0;      // [m] map
  double y = 0.0;      // [m] map
  double depth = 6.0;  // [m] positive down
  double yaw = 0.0;    // [rad] ENU
  double vx = 0.0;     // [m/s] map-frame velocity, for motion blur
  double vy = 0.0;     // [m/s]
};

/// The camera pose of a vehicle at `position` [m] (base_link in map) with `orientation`
/// (base_link -> map) and body-frame velocity `velocity` [m/s], the camera mounted at `mount` [m]
/// in base_link (camera_up_link). NaN fields when the input is not finite.
CameraPose cameraPoseOfVehicle(const Eigen::Vector3d& position,
                               const Eigen::Quaterniond& orientation,
                               const Eigen::Vector3d& velocity, const Eigen::Vector3d& mount);

struct Frame {
  cv::Mat image;          // CV_8UC1
  bool in_view = false;   // the light is inside the image and seen through the shaft
  bool lit = false;       // lit for most of the exposure
  bool labelled = false;  // in_view && lit: what a hand label marks
  double u = 0.0;         // [px] true light centre (valid when in_view)
  double v = 0.0;         // [px]
  double radius = 0.0;    // [px] apparent lens radius
};

class UpwardCameraRenderer {
 public:
  /// Throws std::invalid_argument naming the bad field and its allowed range.
  UpwardCameraRenderer(const CameraSpec& camera, const SceneSpec& scene);
  static std::string validate(const CameraSpec& camera, const SceneSpec& scene);

  /// t: time [s] of the start of the exposure.
  void render(const CameraPose& pose, double t, Frame* out);

  /// Share of [t, t + exposure] during which the light is on.
  double litFraction(double t) const;
  const CameraSpec& camera() const { return cam_; }
  const SceneSpec& scene() const { return scene_; }

 private:
  struct Spot {
    double x, y;    // [m] map, on the ice underside
    double rx, ry;  // [m] semi-axes
    double angle;   // [rad]
    double level;   // [grey] before attenuation
  };
  bool project(const CameraPose& pose, double x, double y, double depth, double* u,
               double* v) const;
  /// occlude (optional): draw only the pixels whose line of sight from that camera pose crosses
  /// the ice underside inside the hole (the rest of the lamp is behind the ice).
  void addDisc(double u, double v, double r, double level, double glow,
               const CameraPose* occlude = nullptr);
  /// The line of sight through pixel (x, y) crosses the ice underside inside the hole.
  bool throughHole(const CameraPose& pose, double x, double y) const;
  void addSpot(const CameraPose& pose, const Spot& s, double gain);

  CameraSpec cam_;
  SceneSpec scene_;
  cv::Mat texture_;             // CV_32F ice brightness factor, texture_res_ per pixel
  double texture_res_ = 0.02;   // [m/px]
  double texture_half_ = 20.0;  // [m] texture covers the axis +- this
  std::vector<Spot> spots_;
  cv::RNG rng_;
  cv::Mat warped_, work_, noise_, blurred_;
  double gain_ = 1.0;        // auto exposure gain
  double last_t_ = -1.0;     // [s] time of the previous frame
  double last_mean_ = -1.0;  // [grey] mean of the previous frame before noise
};

}  // namespace camera
}  // namespace endurance_sim
