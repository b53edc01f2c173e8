#pragma once
// The depth points of one frame inside a box: HERB's perception works on the point cloud near
// the hand only (003 §III-A's "small box", §III-B.2's crop). Only the pixels the box projects
// to are visited, so the cost scales with the box, not the frame.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/robot/camera_intrinsics.h"

namespace handover::vision::herb {

struct BoxPoint {
  Eigen::Vector3d p_box;  ///< In the box's frame.
  float range_m;          ///< Distance from the camera.
  int u, v;               ///< Pixel it came from.
};

/// An oriented box: frame T_world_box, extent [min_box, max_box] in that frame.
struct CropBox {
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d min_box = Eigen::Vector3d::Constant(-0.1);
  Eigen::Vector3d max_box = Eigen::Vector3d::Constant(0.1);
};

/// Appends to `out` (cleared first; its capacity is reused) the points of `depth_m`
/// (sanitised: 0 = no reading) that fall inside `box`, every `step_px`-th pixel in u and v.
/// Returns the pixel rectangle that was scanned (empty when the box is out of view).
cv::Rect cropToBox(const cv::Mat1f& depth_m, const CameraIntrinsics& K,
                   const Eigen::Isometry3d& T_world_camera, const CropBox& box, int step_px,
                   std::vector<BoxPoint>& out);

}  // namespace handover::vision::herb
