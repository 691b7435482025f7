// Classifies the `source` parameter of the upward camera nodelet (ROS-free, OpenCV-free):
//   "0", "1"...              V4L2 device index
//   "/dev/video0"            V4L2 device path
//   "v4l2src ! ... ! appsink" GStreamer pipeline (contains '!')
//   anything else            video file path (replayed at its own frame rate)
#pragma once

#include <string>

namespace endurance_driver {

struct VideoSource {
  enum class Kind { kDeviceIndex, kDevicePath, kGstreamer, kFile };
  Kind kind = Kind::kFile;
  int index = -1;    ///< for kDeviceIndex
  std::string text;  ///< path or pipeline
};

/// Throws std::invalid_argument for an empty source.
VideoSource classifyVideoSource(const std::string& source);

}  // namespace endurance_driver
