#pragma once
// Small geometric helpers the phases share: tool orientations and pose errors.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/control/guarded_descent.h"

namespace handover::task {

/// Where a held box lies relative to the tcp: the grip is on its upper band near its face, so
/// its centre is `ahead_m` further along the tool axis and its bottom `below_m` under the tcp.
struct HeldObjectOffsets {
  double ahead_m;
  double below_m;
};
inline HeldObjectOffsets heldObjectOffsets(const control::GripperModel& gripper,
                                           const Eigen::Vector3d& size_m) {
  return {std::max(0.0, 0.5 * size_m.x() - gripper.grasp_depth_m),
          std::max(0.02, size_m.z() - gripper.grip_below_top_m)};
}

/// The held box tilted in the pads about the closing axis by `tilt_rad` (positive: its far end,
/// ahead along the tool axis, down): how far below the tcp its lowest bottom edge lies. The
/// pads hold it at its near face (grasp_depth_m past it) with the tcp below_m over its bottom
/// (heldObjectOffsets), so its bottom edges lie at −grasp_depth_m and size.x − grasp_depth_m
/// ahead of the tcp; tilted, an edge a ahead sinks by a·sin(tilt) and the bottom rises by
/// below·(1 − cos(tilt)).
inline double heldObjectLowestBelowTcp(const control::GripperModel& gripper,
                                       const Eigen::Vector3d& size_m, double tilt_rad) {
  const double below = heldObjectOffsets(gripper, size_m).below_m;
  const double near_ahead = -gripper.grasp_depth_m;
  const double far_ahead = std::max(0.0, size_m.x() - gripper.grasp_depth_m);
  const double s = std::sin(tilt_rad), c = std::cos(tilt_rad);
  return std::max(near_ahead * s, far_ahead * s) + below * c;
}

/// The tilt about the closing axis (as heldObjectLowestBelowTcp takes it) of a held box whose
/// centre of mass lies `com_ahead_m` ahead of the tcp, horizontally along the tool axis (what
/// the wrist's moment says, heldObjectComAhead): untilted the centre lies
/// size.x/2 − grasp_depth_m ahead and size.z/2 − grip_below_top_m below the tcp, and tilting
/// by t moves it to a·cos(t) − b·sin(t). The grip is a friction grip: a box whose centre lies
/// ahead of the pads turns in them under its weight until the pads' friction holds it
/// (population 2026: the cracker box and the book met the place 2–4 cm higher than untilted).
inline double heldObjectTilt(const control::GripperModel& gripper, const Eigen::Vector3d& size_m,
                             double com_ahead_m) {
  const double a = 0.5 * size_m.x() - gripper.grasp_depth_m;
  const double b = 0.5 * size_m.z() - gripper.grip_below_top_m;
  const double r = std::hypot(a, b);
  if (!(r > 1e-6) || !std::isfinite(com_ahead_m))
    return 0.0;
  return std::acos(std::clamp(com_ahead_m / r, -1.0, 1.0)) - std::atan2(b, a);
}

/// Where the held object's centre of mass lies ahead of the tcp, horizontally along
/// `u_world_ahead` (unit, horizontal), from the external wrench on the tool while it hangs
/// still (world axes, moment about the sensor origin p_world_sensor): the weight's line of
/// action, r × F = M with F = (0, 0, F_z) gives r_x = −M_y / F_z, r_y = M_x / F_z. Empty when the
/// wrist bears less than min_weight_n downward (nothing to measure by).
inline std::optional<double> heldObjectComAhead(const Vector6d& f_ext_world,
                                                const Eigen::Vector3d& p_world_sensor,
                                                const Eigen::Vector3d& p_world_tcp,
                                                const Eigen::Vector3d& u_world_ahead,
                                                double min_weight_n) {
  const double fz = f_ext_world(2);
  if (!(fz < -min_weight_n))
    return std::nullopt;
  const Eigen::Vector2d r(-f_ext_world(4) / fz, f_ext_world(3) / fz);
  const Eigen::Vector2d p_com = p_world_sensor.head<2>() + r;
  return (p_com - p_world_tcp.head<2>()).dot(u_world_ahead.head<2>());
}

inline Eigen::Isometry3d makePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

/// The home orientation turned about world z by `yaw_rad` and pitched down by `pitch_rad`.
inline Eigen::Matrix3d turnedTool(const Eigen::Matrix3d& R_world_home, double yaw_rad,
                                  double pitch_rad = 0.0) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()))
             .toRotationMatrix() *
         R_world_home;
}

/// `R_world_tool` pitched down by `pitch_rad` about the horizontal axis across its tool axis
/// (z): the tool axis tips toward the floor, the closing axis stays where it was.
inline Eigen::Matrix3d pitchedDown(const Eigen::Matrix3d& R_world_tool, double pitch_rad) {
  if (pitch_rad == 0.0)
    return R_world_tool;
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(R_world_tool.col(2));
  if (across.norm() < 1e-9)
    return R_world_tool;
  return Eigen::AngleAxisd(pitch_rad, across.normalized()).toRotationMatrix() * R_world_tool;
}

/// The tool moved back along its own axis by `back_m` and up by `up_m`, orientation kept.
inline Eigen::Isometry3d backAndUp(Eigen::Isometry3d T_world_tcp, double back_m, double up_m) {
  T_world_tcp.translation() -= T_world_tcp.linear().col(2) * back_m;
  T_world_tcp.translation().z() += up_m;
  return T_world_tcp;
}

inline double positionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

inline bool reached(const Eigen::Isometry3d& T, const Eigen::Isometry3d& goal, double tol_m,
                    double tol_rad = 0.05) {
  return control::withinTolerance(T, goal, tol_m, tol_rad);
}

/// The target's position in the current camera frame, through the engine's model.
inline Eigen::Vector3d inCamera(const control::ArmData& arm, const Eigen::Vector3d& p_world) {
  return arm.T_world_camera.inverse() * p_world;
}

}  // namespace handover::task
