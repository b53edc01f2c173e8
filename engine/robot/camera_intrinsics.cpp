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

Eigen::Isometry3d opticalLookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  // Optical axes: z forward, x right, y down (so y = z × x points at the floor).
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << x, z.cross(x), z;
  T.translation() = eye;
  return T;
}

CameraIntrinsics kinectIntrinsics() {
  return CameraIntrinsics{};
}

}  // namespace handover
