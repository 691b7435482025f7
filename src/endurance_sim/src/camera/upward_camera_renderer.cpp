#include "endurance_sim/camera/upward_camera_renderer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace endurance_sim {
namespace camera {

namespace {
constexpr double kMinRange = 0.05;  // [m] closest the camera is drawn to the ice
}  // namespace

std::string UpwardCameraRenderer::validate(const CameraSpec& c, const SceneSpec& s) {
  std::ostringstream os;
  if (c.width < 16 || c.width > 8192) {
    os << "camera width = " << c.width << " px is outside [16, 8192]";
  } else if (c.height < 16 || c.height > 8192) {
    os << "camera height = " << c.height << " px is outside [16, 8192]";
  } else if (!(c.fx > 0.0) || !(c.fy > 0.0)) {
    os << "camera fx, fy = " << c.fx << ", " << c.fy << " px must be > 0";
  } else if (!(c.exposure > 0.0) || !(c.exposure <= 0.5)) {
    os << "camera exposure = " << c.exposure << " s is outside (0, 0.5]";
  } else if (!(c.read_noise >= 0.0) || !(c.shot_noise >= 0.0)) {
    os << "camera read_noise, shot_noise must be >= 0";
  } else if (!(s.hole_radius > 0.0) || !(s.hole_radius <= 10.0)) {
    os << "hole_radius = " << s.hole_radius << " m is outside (0, 10]";
  } else if (!(s.ice_depth > 0.0) || !(s.ice_depth <= 50.0)) {
    os << "ice_depth = " << s.ice_depth << " m is outside (0, 50]";
  } else if (!(s.light_depth < s.ice_depth)) {
    os << "light_depth = " << s.light_depth << " m must be above the ice underside";
  } else if (!(s.blink_hz > 0.0) || !(s.blink_hz <= 50.0)) {
    os << "blink_hz = " << s.blink_hz << " Hz is outside (0, 50]";
  } else if (!(s.blink_duty > 0.0) || !(s.blink_duty < 1.0)) {
    os << "blink_duty = " << s.blink_duty << " is outside (0, 1)";
  } else if (!(s.attenuation >= 0.0) || !(s.attenuation <= 5.0)) {
    os << "attenuation = " << s.attenuation << " 1/m is outside [0, 5]";
  } else if (s.sun_spots < 0 || s.sun_spots > 100 || s.reflections < 0 || s.reflections > 100) {
    os << "sun_spots, reflections must be in [0, 100]";
  } else if (!(s.sun_spot_min_radius > 0.0) || !(s.sun_spot_max_radius >= s.sun_spot_min_radius) ||
             !(s.sun_spot_max_radius <= 2.0)) {
    os << "sun_spot_min_radius, sun_spot_max_radius must satisfy 0 < min <= max <= 2 m";
  } else if (!(s.sun_spot_min_level >= 0.0) || !(s.sun_spot_max_level >= s.sun_spot_min_level) ||
             !(s.sun_spot_max_level <= 5000.0)) {
    os << "sun_spot_min_level, sun_spot_max_level must satisfy 0 <= min <= max <= 5000 grey";
  } else if (!(s.glints_per_frame >= 0.0) || !(s.glints_per_frame <= 50.0)) {
    os << "glints_per_frame = " << s.glints_per_frame << " is outside [0, 50]";
  } else if (!(s.glint_level >= 0.0) || !(s.glint_level <= 5000.0)) {
    os << "glint_level = " << s.glint_level << " grey is outside [0, 5000]";
  } else if (!(s.glint_radius_px >= 0.3) || !(s.glint_radius_px <= 10.0)) {
    os << "glint_radius_px = " << s.glint_radius_px << " px is outside [0.3, 10]";
  } else if (!(s.exposure_target > 0.0) || !(s.exposure_target <= 255.0)) {
    os << "exposure_target = " << s.exposure_target << " grey is outside (0, 255]";
  } else if (!(s.exposure_time_constant > 0.0) || !(s.exposure_time_constant <= 60.0)) {
    os << "exposure_time_constant = " << s.exposure_time_constant << " s is outside (0, 60]";
  } else if (!(s.exposure_gain_min > 0.0) || !(s.exposure_gain_max >= s.exposure_gain_min) ||
             !(s.exposure_gain_max <= 100.0)) {
    os << "exposure_gain_min, exposure_gain_max must satisfy 0 < min <= max <= 100";
  } else if (!(s.distractor_min_range >= 0.0) ||
             !(s.distractor_max_range > s.distractor_min_range) ||
             !(s.distractor_max_range <= 19.0)) {
    os << "distractor ranges must satisfy 0 <= min < max <= 19 m";
  }
  return os.str();
}

UpwardCameraRenderer::UpwardCameraRenderer(const CameraSpec& camera, const SceneSpec& scene)
    : cam_(camera), scene_(scene), rng_(scene.seed) {
  const std::string error = validate(camera, scene);
  if (!error.empty()) {
    throw std::invalid_argument(error);
  }
  // Ice underside: three octaves of smooth noise, mean 1.
  const int n = static_cast<int>(2.0 * texture_half_ / texture_res_);
  texture_ = cv::Mat::zeros(n, n, CV_32F);
  const double scales[] = {1.5, 0.4, 0.1};  // [m] feature sizes
  const double weights[] = {0.6, 0.3, 0.1};
  cv::Mat small, up;
  for (int k = 0; k < 3; ++k) {
    const int m = std::max(4, static_cast<int>(2.0 * texture_half_ / scales[k]));
    small.create(m, m, CV_32F);
    rng_.fill(small, cv::RNG::NORMAL, 0.0, 1.0);
    cv::resize(small, up, texture_.size(), 0, 0, cv::INTER_CUBIC);
    texture_ += weights[k] * up;
  }
  cv::Scalar mean, sd;
  cv::meanStdDev(texture_, mean, sd);
  texture_ = (texture_ - mean[0]) * (scene_.texture_contrast / std::max(1e-9, sd[0])) + 1.0;
  cv::max(texture_, 0.2, texture_);
  // The shaft: covered at the top, so much darker than the ice around it.
  const cv::Point centre(n / 2, n / 2);
  cv::circle(texture_, centre, static_cast<int>(scene_.hole_radius / texture_res_),
             cv::Scalar(scene_.hole_brightness), cv::FILLED, cv::LINE_AA);

  // Persistent distractors on the ice underside around the hole.
  auto place = [&](double rmin, double rmax, double ratio_min, double level_min, double level_max) {
    const double range = rng_.uniform(scene_.distractor_min_range, scene_.distractor_max_range);
    const double bearing = rng_.uniform(0.0, 2.0 * M_PI);
    const double r = rng_.uniform(rmin, rmax);
    Spot s;
    s.x = scene_.hole_x + range * std::cos(bearing);
    s.y = scene_.hole_y + range * std::sin(bearing);
    s.rx = r;
    s.ry = r * rng_.uniform(ratio_min, 1.0);
    s.angle = rng_.uniform(0.0, M_PI);
    s.level = rng_.uniform(level_min, level_max);
    spots_.push_back(s);
  };
  for (int i = 0; i < scene_.sun_spots; ++i) {
    // Sun through thin ice: large, some elongated.
    place(scene_.sun_spot_min_radius, scene_.sun_spot_max_radius, 0.5, scene_.sun_spot_min_level,
          scene_.sun_spot_max_level);
  }
  for (int i = 0; i < scene_.reflections; ++i) {
    place(0.01, 0.03, 0.85, 350.0, 600.0);  // small round specular reflections
  }
}

double UpwardCameraRenderer::litFraction(double t) const {
  const double f = scene_.blink_hz;
  const double d = scene_.blink_duty;
  auto on_time = [&](double time) {  // [s] lit time accumulated since phase 0
    const double p = time * f + scene_.blink_phase;
    const double whole = std::floor(p);
    return (whole * d + std::min(p - whole, d)) / f;
  };
  return (on_time(t + cam_.exposure) - on_time(t)) / cam_.exposure;
}

bool UpwardCameraRenderer::project(const CameraPose& pose, double x, double y, double depth,
                                   double* u, double* v) const {
  const double h = pose.depth - depth;  // [m] height of the point above the camera
  if (h <= 1e-6) {
    return false;
  }
  const double dx = x - pose.x;
  const double dy = y - pose.y;
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  const double bx = c * dx + s * dy;  // base_link
  const double by = -s * dx + c * dy;
  // Optical frame: x = base +y, y = base -x, z = base +z (up).
  *u = cam_.fx * by / h + cam_.cx;
  *v = cam_.fy * (-bx) / h + cam_.cy;
  return true;
}

bool UpwardCameraRenderer::throughHole(const CameraPose& pose, double x, double y) const {
  const double h = pose.depth - scene_.ice_depth;  // [m] camera below the ice underside
  if (h <= 0.0) {
    return true;  // inside the shaft: nothing but the shaft between camera and lamp
  }
  const double by = (x - cam_.cx) / cam_.fx * h;  // base_link offset on the ice plane
  const double bx = -(y - cam_.cy) / cam_.fy * h;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double mx = pose.x + c * bx - s * by - scene_.hole_x;
  const double my = pose.y + s * bx + c * by - scene_.hole_y;
  return mx * mx + my * my < scene_.hole_radius * scene_.hole_radius;
}

void UpwardCameraRenderer::addDisc(double u, double v, double r, double level, double glow,
                                   const CameraPose* occlude) {
  const double sigma = 1.5 * std::max(r, 0.7);  // [px] halo width
  const int reach = static_cast<int>(std::ceil(r + 3.0 * sigma + 1.0));
  const int x0 = std::max(0, static_cast<int>(u) - reach);
  const int x1 = std::min(work_.cols - 1, static_cast<int>(u) + reach);
  const int y0 = std::max(0, static_cast<int>(v) - reach);
  const int y1 = std::min(work_.rows - 1, static_cast<int>(v) + reach);
  for (int y = y0; y <= y1; ++y) {
    float* p = work_.ptr<float>(y);
    for (int x = x0; x <= x1; ++x) {
      const double d = std::hypot(x - u, y - v);
      const double core = std::clamp(r - d + 0.5, 0.0, 1.0);  // anti-aliased lens edge
      const double halo = glow * std::exp(-0.5 * (d * d) / (sigma * sigma));
      if (occlude != nullptr && !throughHole(*occlude, x, y)) {
        continue;  // behind the ice at the rim
      }
      p[x] += static_cast<float>(level * (core + halo));
    }
  }
}

void UpwardCameraRenderer::addSpot(const CameraPose& pose, const Spot& s, double gain) {
  double u = 0.0, v = 0.0;
  if (!project(pose, s.x, s.y, scene_.ice_depth, &u, &v)) {
    return;
  }
  const double h = std::max(kMinRange, pose.depth - scene_.ice_depth);
  const double reach = std::max(s.rx, s.ry) * cam_.fx / h + 2.0;
  if (u < -reach || v < -reach || u > work_.cols + reach || v > work_.rows + reach) {
    return;
  }
  const int x0 = std::max(0, static_cast<int>(u - reach));
  const int x1 = std::min(work_.cols - 1, static_cast<int>(u + reach));
  const int y0 = std::max(0, static_cast<int>(v - reach));
  const int y1 = std::min(work_.rows - 1, static_cast<int>(v + reach));
  const double c = std::cos(pose.yaw), sn = std::sin(pose.yaw);
  const double ca = std::cos(s.angle), sa = std::sin(s.angle);
  const double px = h / cam_.fx;  // [m] per pixel on the ice
  for (int y = y0; y <= y1; ++y) {
    float* p = work_.ptr<float>(y);
    for (int x = x0; x <= x1; ++x) {
      // Pixel offset -> base_link offset on the ice -> map offset -> ellipse frame.
      const double by = (x - u) * px;
      const double bx = -(y - v) * h / cam_.fy;
      const double mx = c * bx - sn * by;
      const double my = sn * bx + c * by;
      const double ex = (ca * mx + sa * my) / s.rx;
      const double ey = (-sa * mx + ca * my) / s.ry;
      const double rho = std::sqrt(ex * ex + ey * ey);  // 1 on the rim
      const double edge = std::clamp((1.0 - rho) * std::min(s.rx, s.ry) / px + 0.5, 0.0, 1.0);
      p[x] += static_cast<float>(gain * s.level * edge);
    }
  }
}

void UpwardCameraRenderer::render(const CameraPose& pose, double t, Frame* out) {
  const int w = cam_.width;
  const int hgt = cam_.height;
  const double range = std::max(kMinRange, pose.depth - scene_.ice_depth);  // [m] to the ice
  const double ice_gain = std::exp(-scene_.attenuation * range);

  // Ice underside: the image plane is parallel to the ice, so pixel -> ice is affine.
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double res = texture_res_;
  const double au = -s * range / (cam_.fx * res), av = -c * range / (cam_.fy * res);
  const double bu = c * range / (cam_.fx * res), bv = -s * range / (cam_.fy * res);
  const double a0 = (pose.x - scene_.hole_x + texture_half_) / res - au * cam_.cx - av * cam_.cy;
  const double b0 = (pose.y - scene_.hole_y + texture_half_) / res - bu * cam_.cx - bv * cam_.cy;
  const cv::Matx23d m(au, av, a0, bu, bv, b0);
  cv::warpAffine(texture_, warped_, m, cv::Size(w, hgt), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  warped_.convertTo(work_, CV_32F, scene_.ice_brightness * ice_gain, scene_.backscatter);

  for (const Spot& sp : spots_) {
    addSpot(pose, sp, ice_gain);
  }

  // The target light, seen only down the shaft.
  Frame f;
  double u = 0.0, v = 0.0;
  const double h_light = pose.depth - scene_.light_depth;  // [m]
  const bool in_front = project(pose, scene_.hole_x, scene_.hole_y, scene_.light_depth, &u, &v);
  bool through_shaft = true;
  if (pose.depth > scene_.ice_depth && in_front) {
    if (scene_.rim_occlusion) {
      through_shaft = throughHole(pose, u, v);  // the lamp's centre can be seen
    } else {
      // Where the line of sight crosses the ice underside, from the shaft axis.
      const double k = (scene_.ice_depth - scene_.light_depth) / h_light;
      const double off = std::hypot(pose.x - scene_.hole_x, pose.y - scene_.hole_y) * k;
      through_shaft = off < scene_.hole_radius - scene_.light_radius;
    }
  }
  const double r_px = in_front ? scene_.light_radius * cam_.fx / h_light : 0.0;
  f.u = u;
  f.v = v;
  f.radius = r_px;
  f.in_view = in_front && through_shaft && u >= 0.0 && v >= 0.0 && u <= w - 1.0 && v <= hgt - 1.0;
  const double lit = litFraction(t);
  f.lit = lit >= 0.5;
  f.labelled = f.in_view && f.lit;
  const CameraPose* occlude = scene_.rim_occlusion ? &pose : nullptr;
  if (in_front && (through_shaft || scene_.rim_occlusion)) {
    const double water_path = pose.depth - std::max(0.0, scene_.light_depth);  // [m]
    const double gain = std::exp(-scene_.attenuation * water_path);
    if (lit > 0.0) {
      addDisc(u, v, r_px, scene_.light_level * gain * lit, scene_.light_glow, occlude);
    }
    if (lit < 1.0) {
      // Specular glare on the dark lens: small, persistent while the lamp is off.
      double gu = 0.0, gv = 0.0;
      project(pose, scene_.hole_x + scene_.glare_offset, scene_.hole_y, scene_.light_depth, &gu,
              &gv);
      addDisc(gu, gv, scene_.glare_radius * cam_.fx / h_light,
              scene_.glare_level * gain * (1.0 - lit), 0.0, occlude);
    }
  }

  // Motion blur along the image motion of the ice during the exposure.
  const double bvx = c * pose.vx + s * pose.vy;
  const double bvy = -s * pose.vx + c * pose.vy;
  const double du = bvy * cam_.exposure * cam_.fx / range;  // [px]
  const double dv = -bvx * cam_.exposure * cam_.fy / range;
  const double len = std::hypot(du, dv);
  if (len >= 1.0) {
    const int ks = 2 * static_cast<int>(std::ceil(0.5 * len)) + 1;
    cv::Mat kernel = cv::Mat::zeros(ks, ks, CV_32F);
    const cv::Point2d mid(ks / 2, ks / 2);
    cv::line(kernel, mid - 0.5 * cv::Point2d(du, dv), mid + 0.5 * cv::Point2d(du, dv),
             cv::Scalar(1.0), 1, cv::LINE_AA);
    kernel /= cv::sum(kernel)[0];
    cv::filter2D(work_, blurred_, -1, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
    std::swap(work_, blurred_);
  }

  // Transient glints: one frame each, anywhere.
  if (scene_.glints_per_frame > 0.0) {
    // Poisson count by inversion (small means).
    const double limit = std::exp(-scene_.glints_per_frame);
    double prod = rng_.uniform(0.0, 1.0);
    int count = 0;
    while (prod > limit && count < 200) {
      ++count;
      prod *= rng_.uniform(0.0, 1.0);
    }
    for (int i = 0; i < count; ++i) {
      addDisc(rng_.uniform(0.0, w - 1.0), rng_.uniform(0.0, hgt - 1.0),
              rng_.uniform(0.3, scene_.glint_radius_px),
              scene_.glint_level * rng_.uniform(0.5, 1.0), 0.2);
    }
  }

  // Auto exposure: the gain follows the previous frame's mean with a first-order lag.
  if (scene_.auto_exposure) {
    if (last_t_ >= 0.0 && t > last_t_ && last_mean_ > 0.0) {
      const double wanted = std::clamp(gain_ * scene_.exposure_target / last_mean_,
                                       scene_.exposure_gain_min, scene_.exposure_gain_max);
      const double a = 1.0 - std::exp(-(t - last_t_) / scene_.exposure_time_constant);
      gain_ += a * (wanted - gain_);
    }
    last_t_ = t;
    cv::Mat clipped;
    cv::min(work_ * gain_, 255.0, clipped);
    last_mean_ = cv::mean(clipped)[0];
    work_ *= gain_;
  }

  // Sensor noise: read noise plus shot noise growing with the signal.
  noise_.create(hgt, w, CV_32F);
  rng_.fill(noise_, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat sigma;
  cv::max(work_, 0.0, sigma);
  sigma = sigma * cam_.shot_noise + cam_.read_noise * cam_.read_noise;
  cv::sqrt(sigma, sigma);
  work_ += noise_.mul(sigma);
  work_.convertTo(f.image, CV_8U);  // saturates
  *out = f;
}

CameraPose cameraPoseOfVehicle(const Eigen::Vector3d& position,
                               const Eigen::Quaterniond& orientation,
                               const Eigen::Vector3d& velocity, const Eigen::Vector3d& mount) {
  CameraPose pose;
  if (!position.allFinite() || !orientation.coeffs().allFinite() || orientation.norm() < 1e-6 ||
      !velocity.allFinite() || !mount.allFinite()) {
    pose.x = pose.y = pose.depth = std::numeric_limits<double>::quiet_NaN();
    return pose;
  }
  const Eigen::Matrix3d r = orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d c = position + r * mount;
  const Eigen::Vector3d v = r * velocity;  // [m/s] map
  pose.x = c.x();
  pose.y = c.y();
  pose.depth = -c.z();
  pose.yaw = std::atan2(r(1, 0), r(0, 0));
  pose.vx = v.x();
  pose.vy = v.y();
  return pose;
}

}  // namespace camera
}  // namespace endurance_sim
