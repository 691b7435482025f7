#pragma once

#include <array>
#include <string>

namespace endurance_dock {

/// Intrinsics as sensor_msgs/CameraInfo carries them (plumb_bob distortion model).
struct CameraIntrinsics {
  int width = 640;    // [px]
  int height = 480;   // [px]
  double fx = 500.0;  // [px] focal length along u
  double fy = 500.0;  // [px] focal length along v
  double cx = 319.5;  // [px] principal point column
  double cy = 239.5;  // [px] principal point row
  /// plumb_bob coefficients in CameraInfo order: k1, k2, p1, p2, k3 (all zero = no distortion).
  std::array<double, 5> distortion{{0.0, 0.0, 0.0, 0.0, 0.0}};
};

/// Direction of an image point from the optical axis (camera optical frame: x right, y down,
/// z along the view). theta_x > 0 toward +u, theta_y > 0 toward +v, as endurance_msgs/LightTarget.
struct Angles {
  double theta_x = 0.0;  // [rad] = atan(x / z)
  double theta_y = 0.0;  // [rad] = atan(y / z)
};

/// Pinhole camera with plumb_bob distortion: pixel <-> angles.
class CameraModel {
 public:
  /// Identity-like default (640x480, f = 500 px, no distortion).
  CameraModel();
  /// Throws std::invalid_argument naming the bad field and its allowed range.
  explicit CameraModel(const CameraIntrinsics& intrinsics);

  /// Empty when the intrinsics are usable, otherwise a message naming the field and range.
  static std::string validate(const CameraIntrinsics& intrinsics);

  const CameraIntrinsics& intrinsics() const { return k_; }

  /// Distorted pixel -> undistorted normalised coordinates (x/z, y/z), iterative inversion.
  void pixelToNormalized(double u, double v, double* x, double* y) const;
  /// Undistorted normalised coordinates -> distorted pixel.
  void normalizedToPixel(double x, double y, double* u, double* v) const;
  Angles pixelToAngles(double u, double v) const;

  /// Full field of view across the image through the principal point. [rad]
  double horizontalFov() const { return hfov_; }
  double verticalFov() const { return vfov_; }

 private:
  void computeFov();

  CameraIntrinsics k_;
  bool distorted_ = false;
  double hfov_ = 0.0;  // [rad]
  double vfov_ = 0.0;  // [rad]
};

}  // namespace endurance_dock
