#include <gtest/gtest.h>

#include <stdexcept>

#include "endurance_driver/camera_source.h"

namespace endurance_driver {
namespace {

TEST(CameraSource, ClassifiesEveryKind) {
  EXPECT_EQ(classifyVideoSource("0").kind, VideoSource::Kind::kDeviceIndex);
  EXPECT_EQ(classifyVideoSource("2").index, 2);
  EXPECT_EQ(classifyVideoSource("/dev/video1").kind, VideoSource::Kind::kDevicePath);
  EXPECT_EQ(classifyVideoSource("v4l2src device=/dev/video0 ! videoconvert ! appsink").kind,
            VideoSource::Kind::kGstreamer);
  EXPECT_EQ(classifyVideoSource("/data/dive3/hole.avi").kind, VideoSource::Kind::kFile);
  EXPECT_EQ(classifyVideoSource("12345.mp4").kind, VideoSource::Kind::kFile);
  EXPECT_THROW(classifyVideoSource(""), std::invalid_argument);
}

}  // namespace
}  // namespace endurance_driver
