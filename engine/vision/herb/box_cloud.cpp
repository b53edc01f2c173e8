#include "engine/vision/herb/box_cloud.h"

#include <algorithm>
#include <cmath>

namespace handover::vision::herb {

cv::Rect cropToBox(const cv::Mat1f& depth_m, const CameraIntrinsics& K,
                   const Eigen::Isometry3d& T_world_camera, const CropBox& box, int step_px,
                   std::vector<BoxPoint>& out) {
  out.clear();
  const Eigen::Isometry3d T_camera_box = T_world_camera.inverse() * box.T_world_box;
  // The pixels the box can cover: its corners' projections, or the whole image when a corner
  // is behind (or nearly at) the camera.
  double u0 = K.width, v0 = K.height, u1 = -1.0, v1 = -1.0;
  bool whole = false;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? box.max_box.x() : box.min_box.x(),
                                 (c & 2) ? box.max_box.y() : box.min_box.y(),
                                 (c & 4) ? box.max_box.z() : box.min_box.z());
    const Eigen::Vector3d p = T_camera_box * corner;
    if (p.z() < 0.05) {
      whole = true;
      break;
    }
    const Eigen::Vector2d uv = K.project(p);
    u0 = std::min(u0, uv.x());
    v0 = std::min(v0, uv.y());
    u1 = std::max(u1, uv.x());
    v1 = std::max(v1, uv.y());
  }
  cv::Rect roi =
      whole
          ? cv::Rect(0, 0, depth_m.cols, depth_m.rows)
          : cv::Rect(cv::Point(static_cast<int>(std::floor(u0)), static_cast<int>(std::floor(v0))),
                     cv::Point(static_cast<int>(std::ceil(u1)) + 1,
                               static_cast<int>(std::ceil(v1)) + 1));
  roi &= cv::Rect(0, 0, depth_m.cols, depth_m.rows);
  if (roi.empty())
    return {};
  const Eigen::Isometry3d T_box_camera = T_camera_box.inverse();
  const Eigen::Matrix3d R = T_box_camera.linear();
  const Eigen::Vector3d t = T_box_camera.translation();
  const int step = std::max(1, step_px);
  for (int v = roi.y; v < roi.y + roi.height; v += step) {
    const float* row = depth_m.ptr<float>(v);
    for (int u = roi.x; u < roi.x + roi.width; u += step) {
      const float z = row[u];
      if (!(z > 0.0f))
        continue;
      const Eigen::Vector3d p_camera((u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z);
      const Eigen::Vector3d p = R * p_camera + t;
      if ((p.array() < box.min_box.array()).any() || (p.array() > box.max_box.array()).any())
        continue;
      out.push_back({p, static_cast<float>(p_camera.norm()), u, v});
    }
  }
  return roi;
}

}  // namespace handover::vision::herb
