#include "engine/robot/camera_intrinsics.h"

namespace handover {

Eigen::Vector2d CameraIntrinsics::project(const Eigen::Vector3d& p_camera) const {
  return {fx * p_camera.x() / p_camera.z() + cx, fy * p_camera.y() / p_camera.z() + cy};
}

Eigen::Vector3d CameraIntrinsics::backproject(double u, double v, double z) const {
  return {(u - cx) / fx * z, (v - cy) / fy * z, z};
}

bool CameraIntrinsics::contains(const Eigen::Vector2d& uv) const {
  return uv.x() >= 0.0 && uv.y() >= 0.0 && uv.x() < width && uv.y() < height;
}

CameraIntrinsics kinectIntrinsics() {
  return CameraIntrinsics{};
}

}  // namespace handover
