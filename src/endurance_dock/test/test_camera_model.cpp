#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "endurance_dock/camera_model.h"

using endurance_dock::Angles;
using endurance_dock::CameraIntrinsics;
using endurance_dock::CameraModel;

TEST(CameraModel, PrincipalPointIsOnAxis) {
  CameraIntrinsics k;
  k.cx = 310.0;
  k.cy = 250.0;
  const CameraModel cam(k);
  const Angles a = cam.pixelToAngles(310.0, 250.0);
  EXPECT_NEAR(a.theta_x, 0.0, 1e-12);
  EXPECT_NEAR(a.theta_y, 0.0, 1e-12);
}

TEST(CameraModel, AnglesFollowPinholeAndSigns) {
  CameraIntrinsics k;
  k.fx = 400.0;
  k.fy = 420.0;
  const CameraModel cam(k);
  // 100 px right of and 42 px below the principal point.
  const Angles a = cam.pixelToAngles(k.cx + 100.0, k.cy + 42.0);
  EXPECT_NEAR(a.theta_x, std::atan(100.0 / 400.0), 1e-12);
  EXPECT_NEAR(a.theta_y, std::atan(42.0 / 420.0), 1e-12);
  EXPECT_GT(a.theta_x, 0.0);  // +u
  EXPECT_GT(a.theta_y, 0.0);  // +v
  const Angles b = cam.pixelToAngles(k.cx - 100.0, k.cy - 42.0);
  EXPECT_NEAR(b.theta_x, -a.theta_x, 1e-12);
  EXPECT_NEAR(b.theta_y, -a.theta_y, 1e-12);
}

TEST(CameraModel, DistortionRoundTrip) {
  CameraIntrinsics k;
  k.distortion = {{-0.28, 0.09, 0.001, -0.0015, -0.01}};
  const CameraModel cam(k);
  for (double x = -0.5; x <= 0.5; x += 0.125) {
    for (double y = -0.4; y <= 0.4; y += 0.1) {
      double u = 0.0, v = 0.0, xr = 0.0, yr = 0.0;
      cam.normalizedToPixel(x, y, &u, &v);
      cam.pixelToNormalized(u, v, &xr, &yr);
      EXPECT_NEAR(xr, x, 1e-6) << "at " << x << ", " << y;
      EXPECT_NEAR(yr, y, 1e-6) << "at " << x << ", " << y;
    }
  }
  // Barrel distortion pulls the image of an off-axis point toward the centre.
  double u = 0.0, v = 0.0;
  cam.normalizedToPixel(0.5, 0.0, &u, &v);
  EXPECT_LT(u - k.cx, 0.5 * k.fx);
}

TEST(CameraModel, FieldOfView) {
  CameraIntrinsics k;  // 640 x 480, f = 500
  const CameraModel cam(k);
  EXPECT_NEAR(cam.horizontalFov(), 2.0 * std::atan(320.0 / 500.0), 1e-9);
  EXPECT_NEAR(cam.verticalFov(), 2.0 * std::atan(240.0 / 500.0), 1e-9);
}

TEST(CameraModel, RejectsBadIntrinsics) {
  CameraIntrinsics k;
  k.fx = 0.0;
  EXPECT_THROW(CameraModel{k}, std::invalid_argument);
  EXPECT_NE(CameraModel::validate(k).find("fx"), std::string::npos);
  k = CameraIntrinsics();
  k.cy = 1e6;
  EXPECT_NE(CameraModel::validate(k).find("cy"), std::string::npos);
  k = CameraIntrinsics();
  k.distortion[1] = std::nan("");
  EXPECT_NE(CameraModel::validate(k).find("D[1]"), std::string::npos);
  EXPECT_TRUE(CameraModel::validate(CameraIntrinsics()).empty());
}
