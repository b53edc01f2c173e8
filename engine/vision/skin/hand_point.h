#pragma once
// The middle point of a hand mask in 3D: its pixel centroid at the mask's median depth
// (000 Fig. 4d; 002: "the palm's centroid").

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/robot/camera_intrinsics.h"

namespace handover::vision {

struct HandPoint {
  bool valid = false;
  cv::Point2d centre_px{-1.0, -1.0};
  Eigen::Vector3d p_camera = Eigen::Vector3d::Zero();
};

/// `mask` and `depth_m` are views of the same region, whose top-left is `offset` in the frame.
/// `depths` is a reusable buffer.
HandPoint handMiddlePoint(const cv::Mat1b& mask, const cv::Mat1f& depth_m, cv::Point offset,
                          const CameraIntrinsics& K, std::vector<float>& depths);

}  // namespace handover::vision
