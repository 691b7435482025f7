// sensor_msgs/CameraInfo -> the ROS-free camera model's intrinsics (plumb-bob K and D).
#pragma once

#include <sensor_msgs/CameraInfo.h>

#include <cstddef>

#include "endurance_dock/camera_model.h"

namespace endurance_dock {

inline CameraIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info) {
  CameraIntrinsics k;
  k.width = static_cast<int>(info.width);
  k.height = static_cast<int>(info.height);
  k.fx = info.K[0];
  k.fy = info.K[4];
  k.cx = info.K[2];
  k.cy = info.K[5];
  for (std::size_t i = 0; i < info.D.size() && i < k.distortion.size(); ++i) {
    k.distortion[i] = info.D[i];
  }
  return k;
}

}  // namespace endurance_dock
