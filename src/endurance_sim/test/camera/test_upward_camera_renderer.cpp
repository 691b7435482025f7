#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <stdexcept>

#include "endurance_sim/camera/upward_camera_renderer.h"

using endurance_sim::camera::CameraPose;
using endurance_sim::camera::CameraSpec;
using endurance_sim::camera::Frame;
using endurance_sim::camera::SceneSpec;
using endurance_sim::camera::UpwardCameraRenderer;

namespace {

// Brightness-weighted centre of the pixels above level within radius r of (u, v).
cv::Point2d brightCentre(const cv::Mat& img, double u, double v, int r, int level) {
  double su = 0.0, sv = 0.0, sw = 0.0;
  for (int y = std::max(0, static_cast<int>(v) - r);
       y <= std::min(img.rows - 1, static_cast<int>(v) + r); ++y) {
    for (int x = std::max(0, static_cast<int>(u) - r);
         x <= std::min(img.cols - 1, static_cast<int>(u) + r); ++x) {
      const int g = img.at<uint8_t>(y, x);
      if (g >= level) {
        su += x;
        sv += y;
        sw += 1.0;
      }
    }
  }
  return sw > 0 ? cv::Point2d(su / sw, sv / sw) : cv::Point2d(-1, -1);
}

SceneSpec quietScene() {
  SceneSpec s;
  s.sun_spots = 0;
  s.reflections = 0;
  s.blink_phase = 0.1;  // lit at t = 0
  return s;
}

}  // namespace

TEST(UpwardCameraRenderer, LabelIsWhereTheLightIsDrawn) {
  UpwardCameraRenderer r(CameraSpec(), quietScene());
  CameraPose pose;
  pose.x = 0.4;  // 0.4 m east of the axis, heading east: the light is behind (aft)
  pose.depth = 6.0;
  Frame f;
  r.render(pose, 0.0, &f);
  ASSERT_TRUE(f.in_view);
  ASSERT_TRUE(f.lit);
  ASSERT_TRUE(f.labelled);
  // Aft of the vehicle = toward +v (image bottom) with the image top forward.
  const double h = 6.0 + 0.5;
  EXPECT_NEAR(f.u, 319.5, 1e-9);
  EXPECT_NEAR(f.v, 239.5 + 500.0 * 0.4 / h, 1e-9);
  EXPECT_NEAR(f.radius, 0.04 * 500.0 / h, 1e-9);
  const cv::Point2d c = brightCentre(f.image, f.u, f.v, 8, 250);
  EXPECT_NEAR(c.x, f.u, 0.5);
  EXPECT_NEAR(c.y, f.v, 0.5);
  // Light to the north while heading east: to the vehicle's left = +u.
  pose.x = 0.0;
  pose.y = -0.4;
  r.render(pose, 0.0, &f);
  EXPECT_GT(f.u, 319.5 + 20.0);
  EXPECT_NEAR(f.v, 239.5, 1e-9);
}

TEST(UpwardCameraRenderer, BlinksAtItsOwnRateAndShowsAGlareWhenOff) {
  SceneSpec s = quietScene();
  s.blink_hz = 1.3;
  s.blink_phase = 0.0;
  CameraSpec cam;
  cam.read_noise = 0.0;
  cam.shot_noise = 0.0;
  UpwardCameraRenderer r(cam, s);
  CameraPose pose;
  pose.depth = 5.0;
  Frame on, off;
  r.render(pose, 0.1, &on);   // phase 0.13: lit
  r.render(pose, 0.5, &off);  // phase 0.65: dark
  EXPECT_TRUE(on.lit);
  EXPECT_FALSE(off.lit);
  EXPECT_TRUE(off.in_view);
  EXPECT_FALSE(off.labelled);  // a person sees no lamp to mark
  EXPECT_EQ(on.image.at<uint8_t>(cvRound(on.v), cvRound(on.u)), 255);
  EXPECT_LT(off.image.at<uint8_t>(cvRound(off.v), cvRound(off.u)), 200);
  // The glare: a small bright spot beside the dark lens, inside where the lit lens was.
  double mx = 0.0;
  cv::Point at;
  cv::minMaxLoc(off.image(cv::Rect(cvRound(off.u) - 10, cvRound(off.v) - 10, 21, 21)), nullptr, &mx,
                nullptr, &at);
  EXPECT_GT(mx, 200.0);
  const double d = std::hypot(at.x - 10.0, at.y - 10.0);
  EXPECT_GT(d, 0.5);
  EXPECT_LT(d, on.radius + 1.0);
  // Partial exposure across a switch gives a partial lit fraction.
  EXPECT_NEAR(r.litFraction(0.5 / 1.3 - 0.004), 0.5, 1e-9);
}

TEST(UpwardCameraRenderer, LightHiddenOutsideTheShaftCone) {
  UpwardCameraRenderer r(CameraSpec(), quietScene());
  CameraPose pose;
  pose.depth = 6.0;
  pose.x = 2.5;  // line of sight hits the ice 2.5 * 4 / 6.5 = 1.54 m from the axis
  Frame f;
  r.render(pose, 0.0, &f);
  EXPECT_FALSE(f.in_view);
  EXPECT_FALSE(f.labelled);
  pose.x = 1.2;  // 0.74 m: through the shaft
  r.render(pose, 0.0, &f);
  EXPECT_TRUE(f.in_view);
}

TEST(UpwardCameraRenderer, IceDimsWithDistanceAndDistractorsPersist) {
  SceneSpec s;
  s.blink_phase = 0.6;  // off: only the distractors are bright
  s.distractor_min_range = 1.5;
  s.distractor_max_range = 2.0;
  CameraSpec cam;
  cam.read_noise = 0.0;
  cam.shot_noise = 0.0;
  UpwardCameraRenderer r(cam, s);
  CameraPose pose;
  pose.x = 3.0;
  Frame near_ice, far_ice;
  pose.depth = 4.0;
  r.render(pose, 0.6, &near_ice);
  pose.depth = 12.0;
  r.render(pose, 0.6, &far_ice);
  // Median brightness of the ice (distractors are a small share of the pixels).
  auto median = [](const cv::Mat& m) {
    cv::Mat v = m.reshape(1, 1).clone();
    cv::sort(v, v, cv::SORT_ASCENDING);
    return v.at<uint8_t>(0, v.cols / 2);
  };
  EXPECT_GT(median(near_ice.image), median(far_ice.image) + 10);
  // Sun spots and reflections are bright in every frame, lamp on or off.
  pose.depth = 7.0;
  pose.x = 0.0;
  int bright_frames = 0;
  for (int k = 0; k < 10; ++k) {
    Frame f;
    r.render(pose, 0.13 * k, &f);
    cv::Mat mask = f.image >= 250;
    // Exclude the light itself.
    cv::circle(mask, cv::Point(cvRound(f.u), cvRound(f.v)), 15, cv::Scalar(0), cv::FILLED);
    bright_frames += cv::countNonZero(mask) > 20 ? 1 : 0;
  }
  EXPECT_EQ(bright_frames, 10);
}

TEST(UpwardCameraRenderer, RejectsBadSpecs) {
  CameraSpec cam;
  cam.fx = -1.0;
  EXPECT_THROW(UpwardCameraRenderer(cam, SceneSpec()), std::invalid_argument);
  SceneSpec s;
  s.blink_duty = 1.5;
  EXPECT_NE(UpwardCameraRenderer::validate(CameraSpec(), s).find("blink_duty"), std::string::npos);
}

TEST(UpwardCameraRenderer, CameraPoseOfATiltedVehicle) {
  // Yawed 90 deg and pitched 0.1 rad: the camera 0.85 m up the body z axis moves forward-ish,
  // the body velocity is rotated into map, the image top follows the yaw.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d mount(0.0, 0.0, 0.85);
  const CameraPose pose = endurance_sim::camera::cameraPoseOfVehicle(
      Eigen::Vector3d(10.0, -2.0, -5.0), q, Eigen::Vector3d(0.3, 0.0, 0.0), mount);
  const Eigen::Vector3d c = Eigen::Vector3d(10.0, -2.0, -5.0) + q * mount;
  EXPECT_NEAR(pose.x, c.x(), 1e-12);
  EXPECT_NEAR(pose.y, c.y(), 1e-12);
  EXPECT_NEAR(pose.depth, -c.z(), 1e-12);
  EXPECT_NEAR(pose.depth, 5.0 - 0.85 * std::cos(0.1), 1e-12);
  EXPECT_NEAR(pose.yaw, M_PI / 2.0, 1e-12);
  EXPECT_NEAR(pose.vx, 0.0, 1e-12);  // forward is +y in map
  EXPECT_NEAR(pose.vy, 0.3 * std::cos(0.1), 1e-12);
  const CameraPose bad = endurance_sim::camera::cameraPoseOfVehicle(
      Eigen::Vector3d(std::nan(""), 0.0, 0.0), q, Eigen::Vector3d::Zero(), mount);
  EXPECT_FALSE(std::isfinite(bad.x));
}

TEST(UpwardCameraRenderer, SceneFileFieldsAndErrorsNameTheField) {
  const std::string path = "/tmp/endurance_sim_scene_test_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream f(path);
    f << "sun_spots: 3\nglints_per_frame: 2.0\nauto_exposure: true\nrim_occlusion: true\n"
         "exposure: 0.02\n";
  }
  SceneSpec scene;
  CameraSpec cam;
  endurance_sim::camera::loadSceneSpec(path, &scene, &cam);
  EXPECT_EQ(scene.sun_spots, 3);
  EXPECT_DOUBLE_EQ(scene.glints_per_frame, 2.0);
  EXPECT_TRUE(scene.auto_exposure);
  EXPECT_TRUE(scene.rim_occlusion);
  EXPECT_DOUBLE_EQ(cam.exposure, 0.02);
  for (const std::string bad : {"glints_per_frame: 99\n", "no_such_field: 1\n",
                                "auto_exposure: maybe\n"}) {
    std::ofstream(path) << bad;
    try {
      endurance_sim::camera::loadSceneSpec(path, &scene, &cam);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad.substr(0, bad.find(':'))), std::string::npos)
          << e.what();
    }
  }
  std::remove(path.c_str());
}

TEST(UpwardCameraRenderer, RimHidesPartOfTheLamp) {
  // With rim occlusion, a lamp whose line of sight grazes the rim is drawn in part: fewer
  // saturated pixels than the same lamp seen well inside the shaft, but some.
  CameraSpec cam;
  cam.read_noise = 0.0;
  cam.shot_noise = 0.0;
  int bright[2] = {0, 0};
  for (const bool at_rim : {false, true}) {
    SceneSpec scene;
    scene.sun_spots = 0;
    scene.reflections = 0;
    scene.rim_occlusion = true;
    scene.light_level = 3000.0;
    UpwardCameraRenderer r(cam, scene);
    CameraPose pose;
    pose.depth = 6.5;
    // The line of sight crosses the ice at (ice - light) / (depth - light) of the offset.
    const double k = (scene.ice_depth - scene.light_depth) / (pose.depth - scene.light_depth);
    pose.x = (at_rim ? scene.hole_radius : 0.5) / k;
    Frame f;
    r.render(pose, 0.0, &f);
    ASSERT_GT(f.radius, 0.0);
    const int half = static_cast<int>(3 * f.radius) + 1;
    const cv::Rect box(static_cast<int>(f.u) - half, static_cast<int>(f.v) - half, 2 * half,
                       2 * half);
    bright[at_rim ? 1 : 0] = cv::countNonZero(f.image(box & cv::Rect(0, 0, 640, 480)) >= 250);
  }
  EXPECT_GT(bright[0], 0);
  EXPECT_GT(bright[1], 0);                // part of it is seen
  EXPECT_LT(bright[1], 0.8 * bright[0]);  // and part is behind the ice
}
