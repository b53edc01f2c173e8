#pragma once
// Pinhole intrinsics of an optical camera frame: z forward, x right, y down (DESIGN.md).

#include <Eigen/Geometry>

namespace handover {

struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 525.0;  // Kinect-like focal length in px (issue 2).
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;

  /// Pixel (u, v) of a point given in the camera frame; undefined for z <= 0.
  Eigen::Vector2d project(const Eigen::Vector3d& p_camera) const;
  /// Point in the camera frame seen at pixel (u, v) with metric depth z.
  Eigen::Vector3d backproject(double u, double v, double z) const;
  bool contains(const Eigen::Vector2d& uv) const;
};

/// Pose of an optical camera frame at `eye` looking at `target`, image "up" toward world +z.
Eigen::Isometry3d opticalLookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

/// Kinect v1 RGB-D geometry: 640×480, f ≈ 525 px.
CameraIntrinsics kinectIntrinsics();

}  // namespace handover
