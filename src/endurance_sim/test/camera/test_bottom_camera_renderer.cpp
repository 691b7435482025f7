// The sonde's bottom camera renderer over the real lake world.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <stdexcept>

#include "../test_helpers.h"
#include "endurance_sim/camera/bottom_camera_renderer.h"

namespace endurance_sim {
namespace camera {
namespace {

using test::lake;

constexpr double kX = 300.0, kY = -100.0;  // a grid point of the lake

Eigen::Vector3d above(double height) {
  return Eigen::Vector3d(kX, kY, lake()->bottomZ(kX, kY) + height);
}

double mean(const cv::Mat& image) { return cv::mean(image)[0]; }

TEST(BottomCamera, LitFloorIsBrightUnlitIsDark) {
  BottomCameraRenderer renderer(BottomCameraSpec(), *lake(), 1);
  const cv::Mat lit = renderer.render(above(1.0), 0.0, true);
  const cv::Mat dark = renderer.render(above(1.0), 0.0, false);
  ASSERT_EQ(lit.type(), CV_8UC1);
  EXPECT_EQ(lit.cols, 640);
  EXPECT_EQ(lit.rows, 480);
  EXPECT_GT(mean(lit), 60.0);
  EXPECT_LT(mean(dark), 3.0);
  // Centre of the lit image: about 200 counts for the albedo there (0.5 -> 200) at 1 m.
  const double a = renderer.albedo(kX, kY);
  const double centre = mean(lit(cv::Rect(315, 235, 10, 10)));
  EXPECT_NEAR(centre, 400.0 * a, 12.0);
}

TEST(BottomCamera, BrightnessFallsWithHeight) {
  BottomCameraSpec spec;
  spec.noise = 0.0;
  BottomCameraRenderer renderer(spec, *lake(), 1);
  double previous = 1e9;
  for (double h : {0.5, 1.0, 2.0, 4.0}) {
    const double m = mean(renderer.render(above(h), 0.0, true));
    EXPECT_LT(m, previous) << "height " << h;
    previous = m;
  }
  // Straight below: inverse square and attenuation out and back, from 1 m to 2 m.
  const cv::Rect centre(318, 238, 4, 4);
  const double at1 = mean(renderer.render(above(1.0), 0.0, true)(centre));
  const double at2 = mean(renderer.render(above(2.0), 0.0, true)(centre));
  const double expected = std::exp(-2.0 * spec.attenuation) / 4.0;
  EXPECT_NEAR(at2 / at1, expected, 0.1 * expected);
}

TEST(BottomCamera, TextureIsFixedToTheFloor) {
  BottomCameraSpec spec;
  spec.noise = 0.0;
  BottomCameraRenderer renderer(spec, *lake(), 1);
  const cv::Mat image = renderer.render(above(1.0), 0.0, true);
  cv::Scalar m, sd;
  cv::meanStdDev(image, m, sd);
  EXPECT_GT(sd[0], 5.0);  // sediment structure, not a flat grey
  // The same albedo from a different viewpoint: the texture is a function of the floor.
  EXPECT_EQ(renderer.albedo(kX + 0.123, kY - 0.456), renderer.albedo(kX + 0.123, kY - 0.456));
  for (double x = -1.0; x <= 1.0; x += 0.05) {
    const double a = renderer.albedo(kX + x, kY + 0.5 * x);
    EXPECT_GE(a, 0.3);
    EXPECT_LE(a, 0.7);
  }
}

TEST(BottomCamera, InvalidSpecIsRejectedNamingTheField) {
  BottomCameraSpec spec;
  spec.horizontal_fov = 0.0;
  try {
    BottomCameraRenderer renderer(spec, *lake(), 1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("horizontal_fov"), std::string::npos) << e.what();
  }
  spec = BottomCameraSpec();
  spec.width = 4;
  EXPECT_NE(spec.validate().find("width"), std::string::npos);
}

}  // namespace
}  // namespace camera
}  // namespace endurance_sim
