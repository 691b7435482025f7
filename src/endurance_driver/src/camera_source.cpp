#include "endurance_driver/camera_source.h"

#include <stdexcept>

namespace endurance_driver {

VideoSource classifyVideoSource(const std::string& source) {
  if (source.empty()) {
    throw std::invalid_argument(
        "parameter ~source is empty (allowed: device index, /dev/videoN, GStreamer pipeline "
        "with '!', or a video file path)");
  }
  VideoSource v;
  v.text = source;
  if (source.find('!') != std::string::npos) {
    v.kind = VideoSource::Kind::kGstreamer;
    return v;
  }
  if (source.find_first_not_of("0123456789") == std::string::npos && source.size() <= 3) {
    v.kind = VideoSource::Kind::kDeviceIndex;
    v.index = std::stoi(source);
    return v;
  }
  if (source.rfind("/dev/", 0) == 0) {
    v.kind = VideoSource::Kind::kDevicePath;
    return v;
  }
  v.kind = VideoSource::Kind::kFile;
  return v;
}

}  // namespace endurance_driver
