#pragma once
// Camera poses and ground truth for the surface detector's tests and bench: an eye-in-hand
// camera approaching an object that stands on the table, obliquely from the robot's side (as
// 000 §3B's side grasp does) or from straight above.

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/robot/camera_intrinsics.h"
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

/// Camera `distance_m` from `target_world`, looking at it (image up = world +z) from `elevation`
/// above the horizontal, at `azimuth` about world z from the direction `toward_robot` (the
/// object's −x: objects stand turned toward the robot's base).
inline Eigen::Isometry3d cameraOblique(
    const Eigen::Vector3d& target_world, const Eigen::Vector3d& toward_robot, double azimuth_rad,
    double elevation_rad, double distance_m,
    const Eigen::Vector3d& look_offset = Eigen::Vector3d::Zero()) {
  Eigen::Vector3d h(toward_robot.x(), toward_robot.y(), 0.0);
  h = Eigen::AngleAxisd(azimuth_rad, Eigen::Vector3d::UnitZ()) * h.normalized();
  const Eigen::Vector3d eye =
      target_world + distance_m * (std::cos(elevation_rad) * h +
                                   std::sin(elevation_rad) * Eigen::Vector3d::UnitZ());
  return opticalLookAt(eye, target_world + look_offset);
}

/// Truth for a detection of face `face` ("top", "end", "side" of a box: sim/tools/
/// render_object_images.cpp; a cylinder's label): where the detector's definition puts the
/// centre and θz. A box: the centre of the visible face of that pair (opposite faces wear the
/// same print; the one facing the camera), θz the world yaw of that face's image x axis
/// (right = up × outward normal), modulo π. A cylinder: its origin (the axis at mid-height), θz
/// the yaw of the object's +x, where the texture's centre column faces (s = 0.5 + θ/2π,
/// sim/render/unit_meshes.cpp), modulo 2π: a label has no symmetry.
struct FaceTruth {
  Eigen::Vector3d p_camera_centre = Eigen::Vector3d::Zero();
  double theta_z_rad = 0.0;
  double theta_period_rad = 2 * std::numbers::pi;
};

inline FaceTruth faceTruth(const VisionScene& scene, const Eigen::Isometry3d& T_world_camera,
                           const std::string& face) {
  auto& world = const_cast<VisionScene&>(scene).world();
  const sim::SimObject& object = world.taskObject();
  const Eigen::Isometry3d T_wo = object.T_world_object();
  const Eigen::Isometry3d T_cw = T_world_camera.inverse();
  FaceTruth t;
  auto yaw = [](const Eigen::Vector3d& v) { return std::atan2(v.y(), v.x()); };
  if (object.spec().shape != sim::ObjectShape::Box) {
    t.p_camera_centre = T_cw * T_wo.translation();
    t.theta_z_rad = yaw(T_wo.linear() * Eigen::Vector3d::UnitX());
    return t;
  }
  const Eigen::Vector3d half = object.spec().halfExtents();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(), up = Eigen::Vector3d::UnitX();
  if (face == "end" || face == "side") {
    normal = face == "end" ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    up = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d to_eye = T_wo.inverse() * T_world_camera.translation();
    if (to_eye.dot(normal) < 0.0)
      normal = -normal;
  }
  t.p_camera_centre = T_cw * (T_wo * normal.cwiseProduct(half));
  t.theta_z_rad = yaw(T_wo.linear() * up.cross(normal));
  t.theta_period_rad = std::numbers::pi;
  return t;
}

/// |a − b| modulo `period`, in [0, period/2].
inline double angleErr(double a, double b, double period) {
  double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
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
