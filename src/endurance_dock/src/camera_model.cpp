#include "endurance_dock/camera_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace endurance_dock {

CameraModel::CameraModel() { computeFov(); }

CameraModel::CameraModel(const CameraIntrinsics& intrinsics) : k_(intrinsics) {
  const std::string error = validate(intrinsics);
  if (!error.empty()) {
    throw std::invalid_argument(error);
  }
  for (double d : k_.distortion) {
    distorted_ = distorted_ || d != 0.0;
  }
  computeFov();
}

std::string CameraModel::validate(const CameraIntrinsics& k) {
  std::ostringstream os;
  if (k.width < 2 || k.width > 16384) {
    os << "camera width = " << k.width << " px is outside [2, 16384]";
  } else if (k.height < 2 || k.height > 16384) {
    os << "camera height = " << k.height << " px is outside [2, 16384]";
  } else if (!std::isfinite(k.fx) || k.fx <= 0.0) {
    os << "camera fx (K[0]) = " << k.fx << " px must be finite and > 0";
  } else if (!std::isfinite(k.fy) || k.fy <= 0.0) {
    os << "camera fy (K[4]) = " << k.fy << " px must be finite and > 0";
  } else if (!std::isfinite(k.cx) || k.cx < 0.0 || k.cx > k.width) {
    os << "camera cx (K[2]) = " << k.cx << " px is outside [0, width]";
  } else if (!std::isfinite(k.cy) || k.cy < 0.0 || k.cy > k.height) {
    os << "camera cy (K[5]) = " << k.cy << " px is outside [0, height]";
  } else {
    for (std::size_t i = 0; i < k.distortion.size(); ++i) {
      if (!std::isfinite(k.distortion[i]) || std::fabs(k.distortion[i]) > 10.0) {
        os << "camera distortion D[" << i << "] = " << k.distortion[i] << " is outside [-10, 10]";
        break;
      }
    }
  }
  return os.str();
}

void CameraModel::pixelToNormalized(double u, double v, double* x, double* y) const {
  const double xd = (u - k_.cx) / k_.fx;
  const double yd = (v - k_.cy) / k_.fy;
  if (!distorted_) {
    *x = xd;
    *y = yd;
    return;
  }
  const double k1 = k_.distortion[0], k2 = k_.distortion[1], p1 = k_.distortion[2],
               p2 = k_.distortion[3], k3 = k_.distortion[4];
  // Fixed-point inversion of the forward model (what cv::undistortPoints does), without its
  // per-call allocations; 20 iterations converge to < 1e-9 for lenses with moderate distortion.
  double xu = xd, yu = yd;
  for (int i = 0; i < 20; ++i) {
    const double r2 = xu * xu + yu * yu;
    const double radial = 1.0 + ((k3 * r2 + k2) * r2 + k1) * r2;
    const double dx = 2.0 * p1 * xu * yu + p2 * (r2 + 2.0 * xu * xu);
    const double dy = p1 * (r2 + 2.0 * yu * yu) + 2.0 * p2 * xu * yu;
    xu = (xd - dx) / radial;
    yu = (yd - dy) / radial;
  }
  *x = xu;
  *y = yu;
}

void CameraModel::normalizedToPixel(double x, double y, double* u, double* v) const {
  const double k1 = k_.distortion[0], k2 = k_.distortion[1], p1 = k_.distortion[2],
               p2 = k_.distortion[3], k3 = k_.distortion[4];
  const double r2 = x * x + y * y;
  const double radial = 1.0 + ((k3 * r2 + k2) * r2 + k1) * r2;
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  *u = k_.fx * xd + k_.cx;
  *v = k_.fy * yd + k_.cy;
}

Angles CameraModel::pixelToAngles(double u, double v) const {
  double x = 0.0, y = 0.0;
  pixelToNormalized(u, v, &x, &y);
  Angles a;
  a.theta_x = std::atan(x);
  a.theta_y = std::atan(y);
  return a;
}

void CameraModel::computeFov() {
  // Pixel edges are at -0.5 and width - 0.5 in the pixel-centre convention of CameraInfo.
  const Angles left = pixelToAngles(-0.5, k_.cy);
  const Angles right = pixelToAngles(k_.width - 0.5, k_.cy);
  const Angles top = pixelToAngles(k_.cx, -0.5);
  const Angles bottom = pixelToAngles(k_.cx, k_.height - 0.5);
  hfov_ = right.theta_x - left.theta_x;
  vfov_ = bottom.theta_y - top.theta_y;
}

}  // namespace endurance_dock
