#pragma once
// One registered RGB-D frame as any camera source delivers it (simulator, file, real sensor).

#include <opencv2/core.hpp>

#include "engine/robot/camera_intrinsics.h"
#include "engine/robot/spatial.h"

namespace handover {

struct RgbdFrame {
  double stamp_s = 0.0;  ///< Time of exposure on the clock the engine was handed.
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  cv::Mat bgr;      ///< CV_8UC3, OpenCV's BGR order.
  cv::Mat depth_m;  ///< CV_32FC1 metres along the optical axis; 0 where the sensor has no reading.
};

}  // namespace handover
