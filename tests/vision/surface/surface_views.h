#pragma once
// Camera poses and ground truth for the surface detector's tests and bench: an eye-in-hand
// camera above an object on the table, looking (nearly) straight down.

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "tests/vision/common/vision_scene.h"

namespace handover::test {

/// Truth for a box's top-face database view: its centre in the camera frame, and θz of the
/// database image's x axis (the object's −y on a box top: sim/tools/render_object_images.cpp)
/// as the detector defines it.
struct SurfaceTruth {
  Eigen::Vector3d p_camera_centre;
  double theta_z_rad = 0.0;
};

/// Camera `height_m` above `target_world`, shifted by `shift_xy`, turned by `yaw_rad` about the
/// vertical, looking at target + look_offset (so slightly tilted when shifted).
inline Eigen::Isometry3d cameraAbove(const Eigen::Vector3d& target_world, double height_m,
                                     double yaw_rad, const Eigen::Vector2d& shift_xy = {0, 0},
                                     const Eigen::Vector3d& look_offset = Eigen::Vector3d::Zero()) {
  const Eigen::Vector3d eye = target_world + Eigen::Vector3d(shift_xy.x(), shift_xy.y(), height_m);
  const Eigen::Vector3d z = (target_world + look_offset - eye).normalized();
  const Eigen::Vector3d x0(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d x = (x0 - x0.dot(z) * z).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << x, z.cross(x), z;
  T.translation() = eye;
  return T;
}

inline SurfaceTruth boxTopTruth(const VisionScene& scene, const Eigen::Isometry3d& T_world_camera) {
  auto& world = const_cast<VisionScene&>(scene).world();
  const sim::SimObject& object = world.taskObject();
  const Eigen::Isometry3d T_world_object = object.T_world_object();
  const Eigen::Vector3d top = T_world_object * Eigen::Vector3d(0, 0, object.spec().size_m.z() / 2);
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  const Eigen::Vector3d axis =
      T_camera_world.linear() * (T_world_object.linear() * -Eigen::Vector3d::UnitY());
  return {T_camera_world * top, std::atan2(axis.y(), axis.x())};
}

/// Wraps an angle difference into (−π, π].
inline double angleDiff(double a, double b) {
  double d = std::fmod(a - b, 2 * std::numbers::pi);
  if (d > std::numbers::pi)
    d -= 2 * std::numbers::pi;
  if (d <= -std::numbers::pi)
    d += 2 * std::numbers::pi;
  return d;
}

}  // namespace handover::test
